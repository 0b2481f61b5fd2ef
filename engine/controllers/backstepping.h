#pragma once
/// `backstepping`: vector backstepping with integral action for the 3-DOF
/// model (the kind of the paper's ref. [46]). With e = eta - eta_d (psi wrapped)
/// and S(r) = [[0,-r,0],[r,0,0],[0,0,0]] (so d/dt J(psi)^T = -S(r) J(psi)^T):
///   z1 = J(psi)^T e,                 z0_dot = z1          (integral state)
///   alpha = J^T eta_d_dot - K1 z1 - KI z0                 (virtual velocity)
///   z2 = nu - alpha
///   tau = M (alpha_dot - z1 - K2 z2) + C(nu) nu + D nu    (nominal model)
/// alpha_dot is analytic, from the reference's derivatives and the measured nu:
///   alpha_dot = -S J^T eta_d_dot + J^T eta_d_ddot - K1 z1_dot - KI z1,
///   z1_dot    = -S z1 + nu - J^T eta_d_dot.
/// The "- z1" coupling term cancels the z1^T z2 cross term of
/// V = z1^T z1 / 2 + z0^T KI z0 / 2 + z2^T z2 / 2, giving
/// V_dot = -z1^T K1 z1 - z2^T K2 z2 for the nominal plant. Gains are per axis
/// in 1/s (K1, K2) and 1/s^2 (KI); defaults from the bandwidth rule
/// (bandwidth_rule.h). Anti-windup: z0_i does not integrate while tau_i is
/// clipped in the direction its growth would push.
#include "../controller.h"
#include "bandwidth_rule.h"

namespace vt {

class BacksteppingController final : public Controller {
 public:
  /// Parameters with the study's defaults (CyberShip II, the paper's circle).
  static ParamSchema Schema();
  /// Parameters with defaults (and gain bounds) derived for a scenario by the rule of bandwidth_rule.h.
  static ParamSchema Schema(const GainContext& ctx);
  explicit BacksteppingController(const ParamValues& params);
  void Reset(const ControllerContext& ctx) override;
  Vec3 Output(const ControllerInput& in) override;
  void Advance(const ControllerInput& in, const Vec3& tau_applied) override;

 private:
  // Gains
  Vec3 k1_, ki_, k2_;
  bool anti_windup_{true};
  // Model
  VesselParams model_;
  double h_{0.01};
  // States
  Vec3 z0_{Vec3::Zero()};  ///< integral of z1 (body frame)
  Vec3 z1_{Vec3::Zero()};  ///< z1 at the current sample
  Vec3 tau_o_{Vec3::Zero()};
};

}  // namespace vt
