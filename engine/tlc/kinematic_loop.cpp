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
  const double psi_f = eta_f(2);
  const Mat3 b1 = B1(psi_f);
  tel_.nu_bar = b1.transpose() * eta_f_dot;
  tel_.error = eta - eta_f;
  tel_.error(2) = WrapToPi(tel_.error(2));
  const Gains g = PiGains(A1(psi_f, tel_.nu_bar), b1, spectrum_);
  tel_.nu_tilde = -g.kp * tel_.error - g.ki * tel_.integral;
  tel_.command = tel_.nu_bar + tel_.nu_tilde;
  return tel_.command;
}

}  // namespace vt::tlc
