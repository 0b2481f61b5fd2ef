#pragma once
/// Reduced-order extended state observer, eq. (36):
///   rho_dot = -beta1 rho - beta1^2 nu - beta1 phi,   d_hat = rho + beta1 nu,
///   phi = F1(nu) + G1 tau + G3 Xi_hat,
/// with tau the applied (saturated) input and Xi_hat the NN's estimate v_n of
/// theta F1 (0 when the NN is off): d_hat then estimates the lumped
/// d + theta F1 - v_n (docs/model.md). Its error obeys d_tilde_dot = -beta1 d_tilde
/// for constant d. The compensation is u_0 = G0 d_hat = M d_hat (G1 G0 = G2 = I).
///
/// Discretised exactly for phi held over the sample and nu measured at both
/// ends: d_hat(k+1) = E d_hat(k) + (1 - E) ((nu(k+1) - nu(k)) / h - phi(k)),
/// E = e^{-beta1 h}. In the variables of (36) that is
///   rho(k+1) = E rho(k) - (1 - E) (c nu(k) + phi(k)),   d_hat = rho + c nu,
/// with c = (1 - E) / h (-> beta1 as h -> 0) in place of beta1.
#include "../types.h"

namespace vt::tlc {

class ReducedEso {
 public:
  struct Params {
    double beta1{5.0};  ///< observer gain = error decay rate (1/s)
  };

  ReducedEso() = default;
  explicit ReducedEso(const Params& p) : p_(p) {}
  /// d_hat(0) = 0.
  void Reset(double h, const Vec3& nu0);
  /// d_hat(k) from rho(k) and the measured nu(k).
  Vec3 Estimate(const Vec3& nu) const { return rho_ + c_ * nu; }
  void Advance(const Vec3& nu, const Vec3& phi) { rho_ = decay_ * rho_ - (1.0 - decay_) * (c_ * nu + phi); }

 private:
  Params p_;
  double decay_{1.0};
  double c_{0.0};
  Vec3 rho_{Vec3::Zero()};
};

}  // namespace vt::tlc
