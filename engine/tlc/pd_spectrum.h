#pragma once
/// The desired closed-loop error dynamics of both TLC loops, eqs. (23)-(24) and
/// (32)-(33): per axis j the PD-eigenvalues rho = -(xi_j +- sqrt(xi_j^2 - 1)) w_j
/// of  e'' + a_j2 e' + a_j1 e = 0  on the augmented error [int e; e], i.e.
///   A_c = [[0, I], [H_1, H_2]],  H_1 = diag(-a_j1),  H_2 = diag(-a_j2),
///   a_j1 = w_j^2,   a_j2 = 2 xi_j w_j - w_j_dot / w_j.
/// The text prints a_j2 = xi_j w_j - w_j_dot / w_j; with a_j2 = xi w the damping
/// ratio would be xi / 2, contradicting its own eigenvalues. kStandard (2 xi w)
/// is the default, kAsPrinted keeps the text (docs/model.md). The bandwidths are
/// constant parameters, so w_j_dot = 0.
#include "../types.h"

namespace vt::tlc {

enum class DampingRule { kAsPrinted = 0, kStandard = 1 };

struct PdSpectrum {
  Vec3 a1{Vec3::Zero()};  ///< a_j1 = w_j^2 (1/s^2)
  Vec3 a2{Vec3::Zero()};  ///< a_j2 (1/s)

  static PdSpectrum FromBandwidth(const Vec3& omega, const Vec3& xi, DampingRule rule) {
    const double factor = rule == DampingRule::kStandard ? 2.0 : 1.0;
    return {omega.cwiseProduct(omega), factor * xi.cwiseProduct(omega)};
  }
  Mat3 H1() const { return Mat3((-a1).asDiagonal()); }
  Mat3 H2() const { return Mat3((-a2).asDiagonal()); }
  /// [[0, I], [H_1, H_2]], the desired A_1c of (23) or A_2c of (32).
  Mat6 Desired() const {
    Mat6 a = Mat6::Zero();
    a.topRightCorner<3, 3>() = Mat3::Identity();
    a.bottomLeftCorner<3, 3>() = H1();
    a.bottomRightCorner<3, 3>() = H2();
    return a;
  }
};

/// The augmented closed-loop matrix [[0, I], [-B K_I, A - B K_P]] of eqs. (22), (31).
inline Mat6 AugmentedClosedLoop(const Mat3& a, const Mat3& b, const Mat3& kp, const Mat3& ki) {
  Mat6 m = Mat6::Zero();
  m.topRightCorner<3, 3>() = Mat3::Identity();
  m.bottomLeftCorner<3, 3>() = -b * ki;
  m.bottomRightCorner<3, 3>() = a - b * kp;
  return m;
}

}  // namespace vt::tlc
