#include "sold.h"

#include <unsupported/Eigen/MatrixFunctions>

namespace vt::tlc {

void Sold::Reset(const Vec3& eta0, const Vec3& deta0, double h) {
  const double tm = p_.t_m;
  // z2_dot = -k1 (z1 - eta_d) - k2 z2 for the chosen form.
  const bool printed = p_.form == Form::kAsPrinted;
  const double k1 = printed ? 1.0 / tm : 1.0 / (tm * tm);
  const double k2 = printed ? 2.0 : 2.0 / tm;
  Eigen::Matrix3d aug = Eigen::Matrix3d::Zero();  // [[A, B], [0, 0]] h
  aug << 0.0, 1.0, 0.0, -k1, -k2, k1, 0.0, 0.0, 0.0;
  const Eigen::Matrix3d phi = (aug * h).exp();
  ad_ = phi.topLeftCorner<2, 2>();
  bd_ = phi.topRightCorner<2, 1>();
  z1_ = eta0;
  z2_ = deta0;
  h_ = h;
  tel_ = {};
}

void Sold::Step(const Vec3& eta_d) {
  const Vec3 z2_start = z2_;
  const Vec3 z1 = ad_(0, 0) * z1_ + ad_(0, 1) * z2_ + bd_(0) * eta_d;
  z2_ = ad_(1, 0) * z1_ + ad_(1, 1) * z2_ + bd_(1) * eta_d;
  z1_ = z1;
  tel_.acceleration = (z2_ - z2_start) / h_;
}

}  // namespace vt::tlc
