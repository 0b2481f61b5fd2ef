#include "pid.h"

#include <algorithm>
#include <cmath>

#include "../angle.h"
#include "bandwidth_rule.h"

namespace vt {
namespace {

// Bandwidth rule (bandwidth_rule.h). tlc has two PI loops per axis: a pole
// pair at the kinematic bandwidth w1 and one at the kinetic w2. A PID has three
// poles; it gets the kinetic pair and one kinematic pole,
//   m s^3 + (d + kd) s^2 + kp s + ki = m (s + w1)(s^2 + 2 xi2 w2 s + w2^2),
// the closed loop of a P position loop at w1 around tlc's own kinetic PI loop.
// (The other choice, the kinematic pair and one kinetic pole, has a 5x weaker
// integral at tlc's defaults and loses the heading in paper-case2:
// docs/controllers.md.)
double Kp(double m, double w1, double xi2, double w2) { return m * (w2 * w2 + 2.0 * xi2 * w1 * w2); }
double Ki(double m, double w1, double w2) { return m * w1 * w2 * w2; }
double Kd(double m, double d, double w1, double xi2, double w2) { return m * (w1 + 2.0 * xi2 * w2) - d; }

}  // namespace

ParamSchema PidController::Schema() { return Schema(StudyGainContext()); }

ParamSchema PidController::Schema(const GainContext& ctx) {
  const StudyBandwidths b = ScaledBandwidths(ctx);
  // A coupled M enters through its diagonal: each axis is placed on its own.
  const VesselParams& model = ctx.model;
  const VesselParams study;
  const double m[3] = {model.m11, model.m22, model.m33};
  const double d[3] = {model.d11, model.d22, model.d33};
  const double m_study[3] = {study.m11, study.m22, study.m33};
  const char* axis[3] = {"surge", "sway", "yaw"};
  const char* unit_p[3] = {"N/m", "N/m", "N m/rad"};
  const char* unit_i[3] = {"N/(m s)", "N/(m s)", "N m/(rad s)"};
  const char* unit_d[3] = {"N s/m", "N s/m", "N m s/rad"};
  ParamSchema s;
  for (int j = 0; j < 3; ++j) {
    const double w1 = b.w1[j], xi2 = b.xi2[j], w2 = b.w2[j];
    // Bounds grow with the mass: 1e4 for CyberShip II's masses or lighter.
    const double hi = Scaled(1e4, std::max(1.0, m[j] / m_study[j]));
    s.push_back({AxisParamName("kp_", j), Kp(m[j], w1, xi2, w2), 0.0, hi, unit_p[j], std::string("proportional gain, ") + axis[j], true, false});
    s.push_back({AxisParamName("ki_", j), Ki(m[j], w1, w2), 0.0, hi, unit_i[j], std::string("integral gain, ") + axis[j], true, false});
    s.push_back({AxisParamName("kd_", j), std::max(0.0, Kd(m[j], d[j], w1, xi2, w2)), 0.0, hi, unit_d[j], std::string("derivative gain, ") + axis[j], true, false});
  }
  return s;
}

PidController::PidController(const ParamValues& params) {
  for (int j = 0; j < 3; ++j) {
    kp_(j) = params.Get(AxisParamName("kp_", j));
    ki_(j) = params.Get(AxisParamName("ki_", j));
    kd_(j) = params.Get(AxisParamName("kd_", j));
  }
}

void PidController::Reset(const ControllerContext& ctx) {
  telemetry_ = {};
  telemetry_.eta_d_filtered = ctx.ref0.eta;
  integral_.setZero();
  error_.setZero();
  tau_o_.setZero();
  h_ = ctx.h;
}

Vec3 PidController::Output(const ControllerInput& in) {
  const Mat3 jt = RotationJ(in.eta(2)).transpose();
  Vec3 e = in.ref.eta - in.eta;
  e(2) = WrapToPi(e(2));
  error_ = jt * e;
  const Vec3 de = jt * in.ref.eta_dot - in.nu;
  telemetry_.eta_d_filtered = in.ref.eta;
  telemetry_.nu_command = jt * in.ref.eta_dot;
  tau_o_ = kp_.cwiseProduct(error_) + ki_.cwiseProduct(integral_) + kd_.cwiseProduct(de);
  return tau_o_;
}

void PidController::Advance(const ControllerInput&, const Vec3& tau_applied) {
  for (int j = 0; j < 3; ++j) {
    const bool clipped = tau_applied(j) != tau_o_(j);
    const bool pushes_further = clipped && (error_(j) * tau_o_(j) > 0.0);
    if (!pushes_further) integral_(j) += error_(j) * h_;
  }
}

}  // namespace vt
