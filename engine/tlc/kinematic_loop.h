#pragma once
/// TLC kinematic loop, eqs. (16) and (19)-(26).
///   nominal inverse (16):     nu_bar = J(psi_d*)^-1 deta_d*
///   error (19):               E1 = eta - eta_d* (psi wrapped), E1_dot = A1 E1 + B1 nu_tilde,
///     A1 = [[0,0,-sin(psi_d*) u_bar - cos(psi_d*) v_bar], [0,0,cos(psi_d*) u_bar - sin(psi_d*) v_bar], [0,0,0]],
///     B1 = J(psi_d*)
///   PI (20), gains (25):      nu_tilde = -K_P1 E1 - K_I1 int E1,
///                             K_I1 = -B1^-1 H11,  K_P1 = B1^-1 (A1 - H12)
///   so that (22) A_1c = [[0, I], [-B1 K_I1, A1 - B1 K_P1]] equals (23) [[0, I], [H11, H12]].
///   command (26):             nu* = nu_bar + nu_tilde
/// Sample order: Command() uses int E1 at k; Advance() integrates E1 to k+1
/// (rectangle rule, the value held over the sample).
/// Anti-windup (beyond the paper, on in the defaults): with `conditional_integration`
/// int E1 holds while any actuator is saturated, when the kinetic loop cannot
/// follow nu* anyway.
#include "pd_spectrum.h"

namespace vt::tlc {

class KinematicLoop {
 public:
  struct Params {
    Vec3 omega{Vec3::Constant(1.0)};  ///< bandwidths w_1j (rad/s), x, y, psi
    Vec3 xi{Vec3::Constant(1.0)};     ///< damping xi_1j
    DampingRule rule{DampingRule::kStandard};
    bool conditional_integration{true};
  };
  struct Gains {
    Mat3 kp{Mat3::Zero()};
    Mat3 ki{Mat3::Zero()};
  };
  struct Telemetry {
    Vec3 error{Vec3::Zero()};     ///< E1 at k
    Vec3 integral{Vec3::Zero()};  ///< int E1 dt at k
    Vec3 nu_bar{Vec3::Zero()};    ///< (16)
    Vec3 nu_tilde{Vec3::Zero()};  ///< (20)
    Vec3 command{Vec3::Zero()};   ///< nu* (26)
  };

  KinematicLoop() = default;
  explicit KinematicLoop(const Params& p)
      : p_(p), spectrum_(PdSpectrum::FromBandwidth(p.omega, p.xi, p.rule)) {}
  void Reset() { tel_ = {}; }
  /// nu*(k) from the measured pose and the filtered reference eta_d*, deta_d*.
  const Vec3& Command(const Vec3& eta, const Vec3& eta_f, const Vec3& eta_f_dot);
  /// int E1 to k+1; `saturated`: some tau_o of sample k was clipped.
  void Advance(double h, bool saturated) {
    if (!(p_.conditional_integration && saturated)) tel_.integral += h * tel_.error;
  }

  static Mat3 A1(double psi_f, const Vec3& nu_bar);
  static Mat3 B1(double psi_f);
  /// Eq. (25) for the linearisation (A1, B1).
  static Gains PiGains(const Mat3& a1, const Mat3& b1, const PdSpectrum& spectrum);

  const PdSpectrum& spectrum() const { return spectrum_; }
  const Telemetry& telemetry() const { return tel_; }

 private:
  Params p_;
  PdSpectrum spectrum_;
  Telemetry tel_;
};

}  // namespace vt::tlc
