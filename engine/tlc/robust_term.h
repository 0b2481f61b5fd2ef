#pragma once
/// Adaptive robust term, eqs. (40)-(41), against the residual of the NN and
/// the ESO:
///   v_r = omega_hat (.) sgn(Psi2)              (40), element-wise
///   omega_hat_dot = Gamma2 |Psi2|^T - Gamma2 gamma omega_hat    (41)
///   u_r = G0 v_r = M v_r
/// with Psi2 = E_Omega2^T P2 G22 (G22 = [0; I]). The text writes Psi2^T in (41);
/// with |Psi2| element-wise (docs/model.md, eq. 41) omega_hat stays non-negative, as a gain must.
/// Option beyond the paper: eps > 0 replaces sgn(Psi2) by the boundary layer
/// tanh(Psi2 / eps) against chattering; eps = 0 is the paper's sgn.
#include "../types.h"
#include "exact_decay.h"

namespace vt::tlc {

class RobustTerm {
 public:
  struct Params {
    double gamma2{1.0};  ///< adaptation gain Gamma2
    double gamma{0.1};   ///< sigma-modification gamma (leakage)
    double eps{0.01};    ///< boundary layer width of tanh (0 = sgn)
  };

  RobustTerm() = default;
  explicit RobustTerm(const Params& p) : p_(p) {}
  void Reset(double h) {
    law_.Configure(p_.gamma2 * p_.gamma, h);
    omega_hat_.setZero();
  }
  /// v_r of (40).
  Vec3 Output(const Vec3& psi2) const;
  void Advance(const Vec3& psi2) { omega_hat_ = law_.Step(omega_hat_, Vec3(p_.gamma2 * psi2.cwiseAbs())); }
  const Vec3& omega_hat() const { return omega_hat_; }

 private:
  Params p_;
  ExactDecay law_;
  Vec3 omega_hat_{Vec3::Zero()};
};

}  // namespace vt::tlc
