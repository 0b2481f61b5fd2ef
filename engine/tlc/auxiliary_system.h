#pragma once
/// Auxiliary anti-saturation system, eqs. (15)/(42), and its output u_s of (43):
///   ||zeta|| > sigma:  zeta_dot = -(S / ||zeta||^2) zeta - K_zeta zeta + dtau,
///                      S = sum_i |E2_i dtau_i| + 1/2 dtau^T dtau
///   ||zeta|| < sigma:  zeta_dot = 0 (as printed)
///   u_s = K_s zeta,    dtau = tau - tau_o (applied minus commanded)
/// (42) prints E_Omega2,i in S; the proof, eq. (53), uses E2,i: the code uses E2.
/// As printed, zeta(0) = 0 can never leave the ball. BallMode::kLeave (the
/// default, docs/model.md) uses zeta_dot = -K_zeta zeta + dtau inside it, so
/// saturation moves zeta out and zeta decays back in when it ends;
/// BallMode::kFrozen keeps the text.
/// The S / ||zeta||^2 term is stiff at the ball's edge; it is integrated
/// linearly implicitly (the decay terms at k+1, their coefficients at k):
///   zeta(k+1) = (zeta(k) + h dtau(k)) / (1 + h (K_zeta + S(k) / ||zeta(k)||^2)),
/// which cannot overshoot through 0 or blow up for any step.
#include "../types.h"

namespace vt::tlc {

class AuxiliarySystem {
 public:
  enum class BallMode { kFrozen = 0, kLeave = 1 };
  struct Params {
    double k_zeta{1.0};  ///< K_zeta = k_zeta I (1/s)
    double k_s{1.0};     ///< K_s = k_s I (1)
    double sigma{0.01};  ///< ball radius sigma (N)
    BallMode inside{BallMode::kLeave};
  };

  AuxiliarySystem() = default;
  explicit AuxiliarySystem(const Params& p) : p_(p) {}
  void Reset() { zeta_.setZero(); }
  /// u_s = K_s zeta(k).
  Vec3 Output() const { return p_.k_s * zeta_; }
  void Advance(const Vec3& dtau, const Vec3& e2, double h);
  const Vec3& zeta() const { return zeta_; }

 private:
  Params p_;
  Vec3 zeta_{Vec3::Zero()};
};

}  // namespace vt::tlc
