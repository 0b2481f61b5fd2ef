#pragma once
/// TLC kinetic loop, eqs. (27)-(35).
///   nominal inverse (27):  tau_bar = G1(nu*)^-1 (nu*_dot - F1(nu*)) = M (nu*_dot - F1(nu*))
///   error (28):            E2 = nu - nu*,  E2_dot = A2(t) E2 + B2 tau_tilde,
///     A2(t) = dF1/dnu at nu* (G1 = M^-1 is constant), B2 = M^-1. The printed
///     alpha11 divides by m32; the Jacobian has M^-1 (m33 for a diagonal M, docs/model.md).
///   PI (29), gains (34):   K_I2 = -B2^-1 H21,  K_P2 = B2^-1 (A2 - H22)
///   so that (31) A_2c = [[0, I], [-B2 K_I2, A2 - B2 K_P2]] equals (32) [[0, I], [H21, H22]].
///   law (35):              tau_k = tau_bar - K_P2 E2 - K_I2 int E2
/// Sample order as the kinematic loop: Law() uses int E2 at k, Advance() integrates.
/// Anti-windup (beyond the paper, on in the defaults): with `conditional_integration`
/// the integral of axis j holds while tau_o,j is clipped and integrating E2,j
/// would push it further (E2,j dtau_j > 0, dtau = tau - tau_o), as in PID
/// clamping; the paper relies on the auxiliary system (42) alone.
#include "../vessel.h"
#include "pd_spectrum.h"

namespace vt::tlc {

class KineticLoop {
 public:
  struct Params {
    Vec3 omega{Vec3::Constant(4.0)};  ///< bandwidths w_2j (rad/s), surge, sway, yaw
    Vec3 xi{Vec3::Constant(1.0)};     ///< damping xi_2j
    DampingRule rule{DampingRule::kStandard};
    bool conditional_integration{true};
  };
  struct Gains {
    Mat3 kp{Mat3::Zero()};
    Mat3 ki{Mat3::Zero()};
  };
  struct Telemetry {
    Vec3 error{Vec3::Zero()};     ///< E2 at k
    Vec3 integral{Vec3::Zero()};  ///< int E2 dt at k
    Vec3 tau_bar{Vec3::Zero()};   ///< (27)
    Vec3 tau_k{Vec3::Zero()};     ///< (35)
  };

  KineticLoop() = default;
  KineticLoop(const Params& p, const VesselParams& model)
      : p_(p), model_(model), spectrum_(PdSpectrum::FromBandwidth(p.omega, p.xi, p.rule)) {}
  void Reset() { tel_ = {}; }
  const Vec3& Law(const Vec3& nu, const Vec3& nu_c, const Vec3& nu_c_dot);
  /// int E2 to k+1; dtau = tau - tau_o of sample k (zero when unsaturated).
  void Advance(double h, const Vec3& dtau);

  /// A2(t) of (28) at the nominal state nu*.
  Mat3 A2(const Vec3& nu_c) const { return NominalDriftJacobian(model_, nu_c); }
  Mat3 B2() const { return MassMatrix(model_).inverse(); }
  /// Eq. (34) for A2.
  Gains PiGains(const Mat3& a2) const;
  const PdSpectrum& spectrum() const { return spectrum_; }
  const Telemetry& telemetry() const { return tel_; }

 private:
  Params p_;
  VesselParams model_;
  PdSpectrum spectrum_;
  Telemetry tel_;
};

}  // namespace vt::tlc
