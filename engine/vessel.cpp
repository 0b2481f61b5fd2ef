#include "vessel.h"

#include "config_error.h"

namespace vt {

void ValidateVessel(const VesselParams& v, const std::string& prefix) {
  const std::pair<const char*, double> masses[] = {{"m11", v.m11}, {"m22", v.m22}, {"m33", v.m33}};
  for (const auto& [name, value] : masses) RequireFiniteInRange(prefix + "." + name, value, 1e-9, 1e9);
  const std::pair<const char*, double> damping[] = {
      {"d11", v.d11}, {"d22", v.d22}, {"d23", v.d23}, {"d32", v.d32}, {"d33", v.d33}};
  for (const auto& [name, value] : damping) RequireFiniteInRange(prefix + "." + name, value, -1e9, 1e9);
}

Mat3 RotationJ(double psi) {
  const double c = std::cos(psi), s = std::sin(psi);
  Mat3 j;
  j << c, -s, 0, s, c, 0, 0, 0, 1;
  return j;
}

Mat3 MassMatrix(const VesselParams& v) { return Vec3(v.m11, v.m22, v.m33).asDiagonal(); }

Mat3 CoriolisMatrix(const VesselParams& v, const Vec3& nu) {
  const double u = nu(0), vv = nu(1);
  Mat3 c;
  c << 0, 0, -v.m22 * vv, 0, 0, v.m11 * u, v.m22 * vv, -v.m11 * u, 0;
  return c;
}

Mat3 DampingMatrix(const VesselParams& v) {
  Mat3 d;
  d << v.d11, 0, 0, 0, v.d22, v.d23, 0, v.d32, v.d33;
  return d;
}

Vec3 NominalDrift(const VesselParams& v, const Vec3& nu) {
  const double u = nu(0), vv = nu(1), r = nu(2);
  // -(C(nu) nu + D nu), written out to keep the step loop cheap.
  const double f1 = v.m22 * vv * r - v.d11 * u;
  const double f2 = -v.m11 * u * r - v.d22 * vv - v.d23 * r;
  const double f3 = (v.m11 - v.m22) * u * vv - v.d32 * vv - v.d33 * r;
  return Vec3(f1 / v.m11, f2 / v.m22, f3 / v.m33);
}

Mat3 NominalDriftJacobian(const VesselParams& v, const Vec3& nu) {
  const double u = nu(0), vv = nu(1), r = nu(2);
  Mat3 a;
  a << -v.d11 / v.m11, v.m22 * r / v.m11, v.m22 * vv / v.m11,  //
      -v.m11 * r / v.m22, -v.d22 / v.m22, -(v.m11 * u + v.d23) / v.m22,  //
      (v.m11 - v.m22) * vv / v.m33, ((v.m11 - v.m22) * u - v.d32) / v.m33, -v.d33 / v.m33;
  return a;
}

}  // namespace vt
