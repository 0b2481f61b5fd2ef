#pragma once
/// `pid`: PID per body axis on the earth-frame tracking error rotated into the
/// body frame, e_b = J(psi)^T (eta_d - eta) (psi error wrapped), with the
/// derivative taken on the velocity error J(psi)^T eta_d_dot - nu (no
/// derivative kick) and clamping anti-windup: the integral does not grow on an
/// axis whose output is saturated in the direction of its error.
///   tau_j = kp_j e_bj + ki_j int e_bj dt + kd_j de_bj
/// Default gains place the poles of m_j s^3 + (d_jj + kd_j) s^2 + kp_j s + ki_j
/// at (s + w1)(s^2 + 2 xi2 w2 s + w2^2) with tlc's bandwidths (bandwidth_rule.h,
/// docs/controllers.md).
#include "../controller.h"
#include "bandwidth_rule.h"

namespace vt {

class PidController final : public Controller {
 public:
  /// Parameters with the study's defaults (CyberShip II, the paper's circle).
  static ParamSchema Schema();
  /// Parameters with defaults (and gain bounds) derived for a scenario by the rule of bandwidth_rule.h.
  static ParamSchema Schema(const GainContext& ctx);
  explicit PidController(const ParamValues& params);
  void Reset(const ControllerContext& ctx) override;
  Vec3 Output(const ControllerInput& in) override;
  void Advance(const ControllerInput& in, const Vec3& tau_applied) override;

 private:
  // Gains
  Vec3 kp_, ki_, kd_;
  // States
  Vec3 integral_{Vec3::Zero()};
  Vec3 error_{Vec3::Zero()};     ///< e_b at the current sample
  Vec3 tau_o_{Vec3::Zero()};     ///< last commanded output
  double h_{0.01};
};

}  // namespace vt
