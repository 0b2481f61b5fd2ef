#include "backstepping.h"

#include "../angle.h"
#include "bandwidth_rule.h"

namespace vt {
namespace {

/// S(r) with d/dt J(psi)^T = -S(r) J(psi)^T.
Mat3 Skew(double r) {
  Mat3 s;
  s << 0, -r, 0, r, 0, 0, 0, 0, 0;
  return s;
}

}  // namespace

ParamSchema BacksteppingController::Schema() { return Schema(StudyGainContext()); }

ParamSchema BacksteppingController::Schema(const GainContext& ctx) {
  const StudyBandwidths b = ScaledBandwidths(ctx);
  const char* axis[3] = {"x / surge", "y / sway", "psi / yaw"};
  ParamSchema s;
  for (int j = 0; j < 3; ++j) {
    const std::string a = axis[j];
    // Kinematic loop z0'' + K1 z0' + KI z0 = 0 gets tlc's s^2 + 2 xi1 w1 s + w1^2.
    s.push_back({AxisParamName("k1_", j), 2.0 * b.xi1[j] * b.w1[j], 1e-3, 50.0, "1/s",
                 "position-error gain K1 (kinematic loop), " + a, true, true});
    s.push_back({AxisParamName("ki_", j), b.w1[j] * b.w1[j], 0.0, 100.0, "1/s^2",
                 "integral gain KI on the body-frame position error, " + a, true, false});
    // Velocity-error loop z2' = -K2 z2 gets tlc's kinetic bandwidth w2.
    s.push_back({AxisParamName("k2_", j), b.w2[j], 1e-3, 100.0, "1/s", "velocity-error gain K2 (kinetic loop), " + a, true,
                 true});
  }
  s.push_back({"anti_windup", 1.0, 0.0, 1.0, "switch",
               "1: the integral stops on an axis whose applied tau is clipped in its direction", false, false});
  return s;
}

BacksteppingController::BacksteppingController(const ParamValues& params) {
  for (int j = 0; j < 3; ++j) {
    k1_(j) = params.Get(AxisParamName("k1_", j));
    ki_(j) = params.Get(AxisParamName("ki_", j));
    k2_(j) = params.Get(AxisParamName("k2_", j));
  }
  anti_windup_ = params.Flag("anti_windup");
}

void BacksteppingController::Reset(const ControllerContext& ctx) {
  telemetry_ = {};
  telemetry_.eta_d_filtered = ctx.ref0.eta;
  model_ = ctx.model;
  h_ = ctx.h;
  z0_.setZero();
  z1_.setZero();
  tau_o_.setZero();
}

Vec3 BacksteppingController::Output(const ControllerInput& in) {
  const Mat3 jt = RotationJ(in.eta(2)).transpose();
  const Mat3 s = Skew(in.nu(2));
  Vec3 e = in.eta - in.ref.eta;
  e(2) = WrapToPi(e(2));
  z1_ = jt * e;
  const Vec3 ref_body_rate = jt * in.ref.eta_dot;
  const Vec3 alpha = ref_body_rate - k1_.cwiseProduct(z1_) - ki_.cwiseProduct(z0_);
  const Vec3 z2 = in.nu - alpha;
  const Vec3 z1_dot = -s * z1_ + in.nu - ref_body_rate;
  const Vec3 alpha_dot =
      -s * ref_body_rate + jt * in.ref.eta_ddot - k1_.cwiseProduct(z1_dot) - ki_.cwiseProduct(z1_);
  const Vec3 accel = alpha_dot - z1_ - k2_.cwiseProduct(z2);
  tau_o_ = MassTimes(model_, accel - NominalDrift(model_, in.nu));

  telemetry_.eta_d_filtered = in.ref.eta;
  telemetry_.nu_command = alpha;
  return tau_o_;
}

void BacksteppingController::Advance(const ControllerInput&, const Vec3& tau_applied) {
  for (int j = 0; j < 3; ++j) {
    // Growing z0_j moves tau_j against z1_j (tau ~ -M K2 KI z0).
    const bool clipped = tau_applied(j) != tau_o_(j);
    const bool pushes_further = clipped && z1_(j) * tau_o_(j) < 0.0;
    if (!(anti_windup_ && pushes_further)) z0_(j) += z1_(j) * h_;
  }
}

}  // namespace vt
