#pragma once
/// `tlc`: the paper's robust adaptive trajectory-linearisation controller,
/// every block of its Fig. 3 (section III, eqs. (16)-(44)):
///   reference filter   NTD (18) | SOLD (17) | bypass         reference_filter.h
///   kinematic loop     (16), (19)-(26) -> nu*                kinematic_loop.h
///   pseudo-diff.       G(s) = k s / (s + k) -> nu*_dot       pseudo_differentiator.h
///   kinetic loop       (27)-(35) -> tau_k                    kinetic_loop.h
///   reduced ESO        (36) -> d_hat, u_0 = M d_hat          reduced_eso.h
///   MLP network        (38)-(39) -> v_n, u_n = M v_n         mlp_network.h
///   robust term        (40)-(41) -> v_r, u_r = M v_r         robust_term.h
///   auxiliary system   (42) -> u_s = K_s zeta                auxiliary_system.h
///   P2                 (46) with P2_dot = 0, once at Reset   lyapunov.h
///   command            tau_o = tau_k + u_s - u_n - u_0 - u_r  (43); the simulator saturates it (44).
/// Psi = E_Omega2^T P2 [0; I] (Psi2 = Psi3, G22 = G33, eq. (37)), E_Omega2 = [int E2; E2].
///
/// Within sample k (docs/model.md):
///   Output(k):  eta_d*(k), deta_d*(k) -> nu*(k) -> nu*_dot(k) -> tau_k(k); Psi(k);
///               d_hat(k), v_n(k), v_r(k), u_s(k) from the states at k -> tau_o(k)
///   (simulator) tau(k) = sat(tau_o(k))
///   Advance(k): filter, int E1, int E2, pseudo-differentiator, ESO (phi with the
///               applied tau(k) and v_n(k)), Phi_hat, omega_hat, zeta (dtau(k)) to k+1.
/// Each block has an ablation switch (eso, nn, robust, aux; ntd = 0 selects SOLD):
/// off means it contributes nothing and its state stays at its initial value.
/// Beyond the paper (docs/model.md): anti_windup (conditional integration of
/// both PI loops, on by default), lag_comp / ref_bypass / h1 < h for the NTD's
/// lag (off: the faithful filter is the default), robust_eps (tanh boundary layer).
#include "../controller.h"
#include "../gain_context.h"
#include "auxiliary_system.h"
#include "kinematic_loop.h"
#include "kinetic_loop.h"
#include "mlp_network.h"
#include "pseudo_differentiator.h"
#include "reduced_eso.h"
#include "reference_filter.h"
#include "robust_term.h"

namespace vt {

class TlcController final : public Controller {
 public:
  /// Every intermediate signal of the last Output(), for tests and diagnosis.
  struct Internals {
    Vec3 nu_c_dot{Vec3::Zero()};  ///< nu*_dot from the pseudo-differentiator
    Vec3 psi{Vec3::Zero()};       ///< Psi2 = Psi3 (row of 3)
    double theta_sq{0.0};         ///< Theta^T Theta
    Vec3 v_n{Vec3::Zero()};       ///< NN estimate of theta F1
    Vec3 d_hat{Vec3::Zero()};
    Vec3 v_r{Vec3::Zero()};
    Vec3 u_s{Vec3::Zero()};
    Vec3 tau_o{Vec3::Zero()};
  };

  /// Parameters with the study's defaults (CyberShip II, the paper's circle).
  static ParamSchema Schema();
  /// Parameters with defaults (and gain bounds) derived for a scenario by the rule of bandwidth_rule.h.
  static ParamSchema Schema(const GainContext& ctx);
  explicit TlcController(const ParamValues& params);
  void Reset(const ControllerContext& ctx) override;
  Vec3 Output(const ControllerInput& in) override;
  void Advance(const ControllerInput& in, const Vec3& tau_applied) override;

  const Internals& internals() const { return internals_; }
  const tlc::KinematicLoop& kinematic_loop() const { return kinematic_; }
  const tlc::KineticLoop& kinetic_loop() const { return kinetic_; }
  const tlc::ReferenceFilter& reference_filter() const { return filter_; }

 private:
  struct Switches {
    bool eso{true}, nn{true}, robust{true}, aux{true};
  };
  // Configuration (from the parameters; the model arrives at Reset)
  tlc::ReferenceFilter::Params filter_params_;
  tlc::KinematicLoop::Params kinematic_params_;
  tlc::KineticLoop::Params kinetic_params_;
  tlc::PseudoDifferentiator::Params pseudo_params_;
  tlc::ReducedEso::Params eso_params_;
  tlc::MlpNetwork::Params nn_params_;
  tlc::RobustTerm::Params robust_params_;
  tlc::AuxiliarySystem::Params aux_params_;
  double q2_{1.0};
  Switches on_;
  // Blocks (their states) and the model
  VesselParams model_;
  double h_{0.01};
  Mat6 p2_{Mat6::Identity()};
  tlc::ReferenceFilter filter_;
  tlc::KinematicLoop kinematic_;
  tlc::PseudoDifferentiator pseudo_;
  tlc::KineticLoop kinetic_;
  tlc::ReducedEso eso_;
  tlc::MlpNetwork nn_;
  tlc::RobustTerm robust_;
  tlc::AuxiliarySystem aux_;
  Internals internals_;
};

}  // namespace vt
