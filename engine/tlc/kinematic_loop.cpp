#include "kinematic_loop.h"

#include <cmath>

#include "../angle.h"
#include "../vessel.h"

namespace vt::tlc {

Mat3 KinematicLoop::A1(double psi_f, const Vec3& nu_bar) {
  const double c = std::cos(psi_f), s = std::sin(psi_f);
  Mat3 a = Mat3::Zero();
  a(0, 2) = -s * nu_bar(0) - c * nu_bar(1);
  a(1, 2) = c * nu_bar(0) - s * nu_bar(1);
  return a;
}

Mat3 KinematicLoop::B1(double psi_f) { return RotationJ(psi_f); }

KinematicLoop::Gains KinematicLoop::PiGains(const Mat3& a1, const Mat3& b1, const PdSpectrum& spectrum) {
  const Mat3 b1_inv = b1.transpose();  // a rotation
  return {b1_inv * (a1 - spectrum.H2()), -b1_inv * spectrum.H1()};
}

const Vec3& KinematicLoop::Command(const Vec3& eta, const Vec3& eta_f, const Vec3& eta_f_dot) {
  // One sincos of psi_d* serves J(psi_d*)^-1 of (16) and A1 of (19).
  const double c = std::cos(eta_f(2)), s = std::sin(eta_f(2));
  tel_.nu_bar << c * eta_f_dot(0) + s * eta_f_dot(1), -s * eta_f_dot(0) + c * eta_f_dot(1), eta_f_dot(2);
  tel_.error = eta - eta_f;
  tel_.error(2) = WrapToPi(tel_.error(2));
  // -K_P1 E1 - K_I1 int E1 of (25) for their structure: B1^-1 = J^T, A1 has
  // only its third column, H11 and H12 are diagonal, so
  //   nu_tilde = -J^T (A1 E1 + a2 .* E1 + a1 .* int E1).
  const double a1_02 = -s * tel_.nu_bar(0) - c * tel_.nu_bar(1), a1_12 = c * tel_.nu_bar(0) - s * tel_.nu_bar(1);
  const Vec3 w = spectrum_.a2.cwiseProduct(tel_.error) + spectrum_.a1.cwiseProduct(tel_.integral) +
                 Vec3(a1_02 * tel_.error(2), a1_12 * tel_.error(2), 0.0);
  tel_.nu_tilde << -(c * w(0) + s * w(1)), -(-s * w(0) + c * w(1)), -w(2);
  tel_.command = tel_.nu_bar + tel_.nu_tilde;
  return tel_.command;
}

}  // namespace vt::tlc
