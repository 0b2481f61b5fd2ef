#pragma once
/// `adsmc`: adaptive dynamic-surface sliding-mode control (the kind of the
/// paper's ref. [47]). With e = eta - eta_d (psi wrapped):
///   alpha   = J(psi)^T (eta_d_dot - K1 e)             virtual velocity
///   T_f alpha_f_dot + alpha_f = alpha,  alpha_f(0) = alpha(0)
///                                                     dynamic surface: the
///                                                     filter supplies alpha_f_dot
///   s       = nu - alpha_f                            sliding surface (velocity error)
///   tau     = M (alpha_f_dot - K2 s) + C(nu) nu + D nu - k_hat .* sat(s / phi)
///   k_hat_dot = gamma .* |s|,  k_hat in [0, k_max]    adaptively growing switching gain
/// sat() is the boundary layer (linear inside |s| < phi) against chattering.
/// The switching gain grows for as long as the surface is not reached, and
/// keeps growing slowly inside the layer (its equivalent gain k_hat / phi then
/// shrinks the residual s); k_max bounds it (no gain beyond the actuator's
/// limit helps). Defaults of K1, K2 and T_f from the bandwidth rule
/// (bandwidth_rule.h); the switching gain is the method's own.
#include "../controller.h"
#include "bandwidth_rule.h"

namespace vt {

class AdsmcController final : public Controller {
 public:
  /// Parameters with the study's defaults (CyberShip II, the paper's circle).
  static ParamSchema Schema();
  /// Parameters with defaults (and gain bounds) derived for a scenario by the rule of bandwidth_rule.h.
  static ParamSchema Schema(const GainContext& ctx);
  explicit AdsmcController(const ParamValues& params);
  void Reset(const ControllerContext& ctx) override;
  Vec3 Output(const ControllerInput& in) override;
  void Advance(const ControllerInput& in, const Vec3& tau_applied) override;

 private:
  Vec3 VirtualControl(const ControllerInput& in) const;

  // Gains
  Vec3 k1_, k2_, gamma_, k0_, k_max_, phi_;
  double t_f_{0.25};
  // Model
  VesselParams model_;
  double h_{0.01};
  // States
  Vec3 alpha_f_{Vec3::Zero()};  ///< filtered virtual control
  Vec3 alpha_{Vec3::Zero()};    ///< unfiltered virtual control at the current sample
  Vec3 s_{Vec3::Zero()};        ///< sliding variable at the current sample
  Vec3 k_hat_{Vec3::Zero()};    ///< switching gain (N, N, N m)
};

}  // namespace vt
