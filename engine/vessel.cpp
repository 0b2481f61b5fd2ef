#include "vessel.h"

#include <cmath>

#include "config_error.h"

namespace vt {

const std::vector<VesselCoefficient>& VesselCoefficients() {
  static const std::vector<VesselCoefficient> table = {
      {"m11", &VesselParams::m11, "kg", "surge mass incl. added mass"},
      {"m22", &VesselParams::m22, "kg", "sway mass incl. added mass"},
      {"m33", &VesselParams::m33, "kg m^2", "yaw inertia incl. added inertia"},
      {"m23", &VesselParams::m23, "kg m", "sway-yaw mass coupling m x_g - Y_rdot"},
      {"m32", &VesselParams::m32, "kg m", "yaw-sway mass coupling m x_g - N_vdot"},
      {"d11", &VesselParams::d11, "kg/s", "linear surge damping"},
      {"d22", &VesselParams::d22, "kg/s", "linear sway damping"},
      {"d23", &VesselParams::d23, "kg m/s", "sway-yaw coupling damping"},
      {"d32", &VesselParams::d32, "kg m/s", "yaw-sway coupling damping"},
      {"d33", &VesselParams::d33, "kg m^2/s", "linear yaw damping"},
      {"d11q", &VesselParams::d11q, "kg/m", "quadratic surge damping (force d11q |u| u)"},
      {"d22q", &VesselParams::d22q, "kg/m", "quadratic sway damping (force d22q |v| v)"},
      {"d33q", &VesselParams::d33q, "kg m^2", "quadratic yaw damping (moment d33q |r| r)"},
      {"length", &VesselParams::length, "m", "length; the default gains' time scale sqrt(length / 1.255 m)"},
  };
  return table;
}

void ValidateVessel(const VesselParams& v, const std::string& prefix) {
  for (const VesselCoefficient& c : VesselCoefficients()) {
    const std::string name = c.name;
    const bool mass = name == "m11" || name == "m22" || name == "m33";
    const bool quadratic = name == "d11q" || name == "d22q" || name == "d33q";
    const double lo = mass ? 1e-9 : (quadratic ? 0.0 : (name == "length" ? 1e-3 : -1e12));
    const double hi = name == "length" ? 1e4 : 1e12;
    RequireFiniteInRange(prefix + "." + name, v.*c.field, lo, hi);
  }
  // The sway-yaw block must be invertible with the sign of a physical inertia.
  if (v.m22 * v.m33 - v.m23 * v.m32 <= 1e-12 * v.m22 * v.m33) {
    throw ConfigError(prefix + ".m23", "m22 m33 - m23 m32 must be > 0 (M positive definite)");
  }
}

Mat3 RotationJ(double psi) {
  const double c = std::cos(psi), s = std::sin(psi);
  Mat3 j;
  j << c, -s, 0, s, c, 0, 0, 0, 1;
  return j;
}

Mat3 MassMatrix(const VesselParams& v) {
  Mat3 m;
  m << v.m11, 0, 0, 0, v.m22, v.m23, 0, v.m32, v.m33;
  return m;
}

Vec3 MassTimes(const VesselParams& v, const Vec3& a) {
  if (HasDiagonalMass(v)) return Vec3(v.m11 * a(0), v.m22 * a(1), v.m33 * a(2));
  return Vec3(v.m11 * a(0), v.m22 * a(1) + v.m23 * a(2), v.m32 * a(1) + v.m33 * a(2));
}

Vec3 MassSolve(const VesselParams& v, const Vec3& f) {
  if (HasDiagonalMass(v)) return Vec3(f(0) / v.m11, f(1) / v.m22, f(2) / v.m33);
  const double det = v.m22 * v.m33 - v.m23 * v.m32;
  return Vec3(f(0) / v.m11, (v.m33 * f(1) - v.m23 * f(2)) / det, (v.m22 * f(2) - v.m32 * f(1)) / det);
}

Mat3 CoriolisMatrix(const VesselParams& v, const Vec3& nu) {
  const double u = nu(0), vv = nu(1), r = nu(2);
  const double a = v.m22 * vv + 0.5 * (v.m23 + v.m32) * r;
  Mat3 c;
  c << 0, 0, -a, 0, 0, v.m11 * u, a, -v.m11 * u, 0;
  return c;
}

Mat3 DampingMatrix(const VesselParams& v) {
  Mat3 d;
  d << v.d11, 0, 0, 0, v.d22, v.d23, 0, v.d32, v.d33;
  return d;
}

Vec3 NominalDrift(const VesselParams& v, const Vec3& nu) {
  if (HasPaperForm(v)) return PaperDrift(v, nu);
  const double u = nu(0), vv = nu(1), r = nu(2);
  const double mc = 0.5 * (v.m23 + v.m32);
  // -(C(nu) nu + D nu + D_q(nu) nu), written out to keep the step loop cheap. The
  // coupling and quadratic terms are exact zeros for the paper's vessel, so
  // its values are unchanged.
  const double f1 = (v.m22 * vv + mc * r) * r - v.d11 * u - v.d11q * std::abs(u) * u;
  const double f2 = -v.m11 * u * r - v.d22 * vv - v.d23 * r - v.d22q * std::abs(vv) * vv;
  const double f3 = (v.m11 - v.m22) * u * vv - mc * u * r - v.d32 * vv - v.d33 * r - v.d33q * std::abs(r) * r;
  return MassSolve(v, Vec3(f1, f2, f3));
}

Mat3 NominalDriftJacobian(const VesselParams& v, const Vec3& nu) {
  const double u = nu(0), vv = nu(1), r = nu(2);
  const double mc = 0.5 * (v.m23 + v.m32);
  Mat3 n;  // d/dnu of -(C nu + D nu + D_q nu)
  n << -v.d11 - 2.0 * v.d11q * std::abs(u), v.m22 * r, v.m22 * vv + 2.0 * mc * r,  //
      -v.m11 * r, -v.d22 - 2.0 * v.d22q * std::abs(vv), -v.m11 * u - v.d23,  //
      (v.m11 - v.m22) * vv - mc * r, (v.m11 - v.m22) * u - v.d32, -mc * u - v.d33 - 2.0 * v.d33q * std::abs(r);
  Mat3 a;
  for (int j = 0; j < 3; ++j) a.col(j) = MassSolve(v, n.col(j));
  return a;
}

}  // namespace vt
