#include "adsmc.h"

#include <algorithm>
#include <cmath>

#include "../angle.h"
#include "bandwidth_rule.h"

namespace vt {

ParamSchema AdsmcController::Schema() { return Schema(StudyGainContext()); }

ParamSchema AdsmcController::Schema(const GainContext& ctx) {
  const StudyBandwidths b = ScaledBandwidths(ctx);
  const char* axis[3] = {"x / surge", "y / sway", "psi / yaw"};
  const char* unit_s[3] = {"m/s", "m/s", "rad/s"};
  const char* unit_k[3] = {"N", "N", "N m"};
  const char* unit_g[3] = {"N/m", "N/m", "N m/rad"};
  // Boundary layers at the edge of what the sampled loop supports: inside the
  // layer the switching term is the linear gain k_max / phi, and its bandwidth
  // k_max / (phi m) is held at 1 / h. Twice that chatters
  // (docs/controllers.md); wider layers leave a larger residual. The switching
  // gain's bound is the actuator limit (10 N in the study).
  const VesselParams& model = ctx.model;
  const double m[3] = {model.m11, model.m22, model.m33};
  ParamSchema s;
  for (int j = 0; j < 3; ++j) {
    const std::string a = axis[j];
    // First-order position loop at the kinematic bandwidth, velocity loop at the kinetic one.
    s.push_back({AxisParamName("k1_", j), b.w1[j], 1e-3, 50.0, "1/s", "position-error gain K1 (kinematic loop), " + a, true,
                 true});
    s.push_back({AxisParamName("k2_", j), b.w2[j], 1e-3, 100.0, "1/s", "sliding-surface gain K2 (kinetic loop), " + a, true,
                 true});
    const double f = ctx.force_scale(j), k_max = Scaled(10.0, f);
    s.push_back({AxisParamName("gamma_", j), Scaled(100.0, f), 0.0, Scaled(1e4, f), std::string(unit_g[j]),
                 "adaptation rate of the switching gain, k_hat_dot = gamma |s|, " + a, true, false});
    s.push_back({AxisParamName("k0_", j), 0.0, 0.0, Scaled(100.0, f), unit_k[j], "initial switching gain k_hat(0), " + a, false, false});
    s.push_back({AxisParamName("kmax_", j), k_max, 0.0, Scaled(1e3, f), unit_k[j], "upper bound of the switching gain, " + a, true, false});
    s.push_back({AxisParamName("phi_", j), k_max * ctx.h / m[j], 1e-4, 10.0, unit_s[j], "boundary-layer width of sat(s / phi), " + a, true,
                 true});
  }
  s.push_back({"t_f", 1.0 / b.k_pd, 1e-3, 10.0, "s",
               "time constant of the first-order filter on the virtual control (dynamic surface)", true, true});
  return s;
}

AdsmcController::AdsmcController(const ParamValues& params) {
  for (int j = 0; j < 3; ++j) {
    k1_(j) = params.Get(AxisParamName("k1_", j));
    k2_(j) = params.Get(AxisParamName("k2_", j));
    gamma_(j) = params.Get(AxisParamName("gamma_", j));
    k0_(j) = params.Get(AxisParamName("k0_", j));
    k_max_(j) = params.Get(AxisParamName("kmax_", j));
    phi_(j) = params.Get(AxisParamName("phi_", j));
  }
  t_f_ = params.Get("t_f");
}

Vec3 AdsmcController::VirtualControl(const ControllerInput& in) const {
  Vec3 e = in.eta - in.ref.eta;
  e(2) = WrapToPi(e(2));
  return RotationJ(in.eta(2)).transpose() * (in.ref.eta_dot - k1_.cwiseProduct(e));
}

void AdsmcController::Reset(const ControllerContext& ctx) {
  telemetry_ = {};
  telemetry_.eta_d_filtered = ctx.ref0.eta;
  model_ = ctx.model;
  h_ = ctx.h;
  ControllerInput first;
  first.t = ctx.t0;
  first.eta = ctx.eta0;
  first.nu = ctx.nu0;
  first.ref = ctx.ref0;
  alpha_f_ = VirtualControl(first);  // the filter starts at rest on alpha(0): no initial peak
  alpha_.setZero();
  s_.setZero();
  k_hat_ = k0_.cwiseMin(k_max_);
}

Vec3 AdsmcController::Output(const ControllerInput& in) {
  alpha_ = VirtualControl(in);
  const Vec3 alpha_f_dot = (alpha_ - alpha_f_) / t_f_;
  s_ = in.nu - alpha_f_;
  Vec3 switching;
  for (int j = 0; j < 3; ++j) switching(j) = k_hat_(j) * std::clamp(s_(j) / phi_(j), -1.0, 1.0);
  const Vec3 accel = alpha_f_dot - k2_.cwiseProduct(s_);
  telemetry_.eta_d_filtered = in.ref.eta;
  telemetry_.nu_command = alpha_f_;
  telemetry_.omega_hat = k_hat_;
  return MassTimes(model_, accel - NominalDrift(model_, in.nu)) - switching;
}

void AdsmcController::Advance(const ControllerInput&, const Vec3&) {
  // The filter is integrated exactly for the zero-order-held alpha.
  alpha_f_ = alpha_ + (alpha_f_ - alpha_) * std::exp(-h_ / t_f_);
  for (int j = 0; j < 3; ++j) k_hat_(j) = std::min(k_max_(j), k_hat_(j) + gamma_(j) * std::abs(s_(j)) * h_);
}

}  // namespace vt
