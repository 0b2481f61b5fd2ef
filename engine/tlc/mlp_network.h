#pragma once
/// Neural network with minimum learning parameter (MLP), eqs. (38)-(39). The
/// RBF network W^T Theta(Z) of (13) is not learnt weight by weight: only the
/// scalar Phi = ||W||^2 is estimated.
///   v_n = 1/2 Psi3^T Phi_hat Theta^T Theta                           (38)
///   Phi_hat_dot = Gamma1/2 Psi3 Psi3^T Theta^T Theta - kappa Gamma1 Phi_hat    (39)
///   u_n = G4 v_n = M v_n   (G1 G4 = G3 = I, eq. (4))
/// with Psi3 = E_Omega2^T P2 G33 (a row of 3, G33 = [0; I]) and v_n the
/// estimate of theta F1 (acceleration level). Input Z = nu; the l Gaussian nodes
///   Theta_i(Z) = exp(-||Z - c_i||^2 / (2 b^2)),  c_i = (-s + 2 s i / (l - 1)) [1, 1, 1]
/// lie on the diagonal of nu-space, spread over [-s, s] (c_0 = 0 when l = 1).
/// Phi_hat is advanced with the exact first-order step (exact_decay.h): it
/// starts at 0 and can never become negative.
#include <array>

#include "../types.h"
#include "exact_decay.h"

namespace vt::tlc {

class MlpNetwork {
 public:
  static constexpr int kMaxNodes = 25;
  struct Params {
    double gamma1{1.0};       ///< adaptation gain Gamma1
    double kappa{0.01};       ///< kappa-correction (leakage) against drift
    int nodes{5};             ///< hidden nodes l (1..kMaxNodes)
    double centre_span{1.0};  ///< s: centres spread over [-s, s] on each axis
    double width{1.0};        ///< b: Gaussian width
  };

  MlpNetwork() : MlpNetwork(Params{}) {}
  /// Computes the centres c_i and 1 / b^2 once.
  explicit MlpNetwork(const Params& p);
  void Reset(double h);
  /// Theta(Z)^T Theta(Z).
  double BasisNormSquared(const Vec3& z) const;
  /// v_n of (38) from Psi3 and Theta^T Theta at k.
  Vec3 Compensation(const Vec3& psi3, double theta_sq) const { return 0.5 * phi_hat_ * theta_sq * psi3; }
  void Advance(const Vec3& psi3, double theta_sq) {
    phi_hat_ = law_.Step(phi_hat_, 0.5 * p_.gamma1 * psi3.squaredNorm() * theta_sq);
  }
  double phi_hat() const { return phi_hat_; }

 private:
  Params p_;
  ExactDecay law_;
  double phi_hat_{0.0};
  int nodes_{0};  ///< p_.nodes within [0, kMaxNodes] (the schema bounds it)
  std::array<double, kMaxNodes> centre_{};
  double inv_b2_{1.0};
};

}  // namespace vt::tlc
