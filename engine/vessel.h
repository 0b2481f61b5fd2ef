#pragma once
/// The 3-DOF surface-vessel model of the paper, eqs. (1)-(3), generalised to
/// the standard 3-DOF form of Fossen (2021, ch. 6-7):
///   eta_dot = J(psi) nu
///   M nu_dot + C(nu) nu + D nu + D_q(nu) nu = tau + Xi(nu) + b(t)
/// with M = M_RB + M_A = [[m11,0,0],[0,m22,m23],[0,m32,m33]] (sway-yaw coupling
/// from x_g and Y_rdot, N_vdot), linear D = [[d11,0,0],[0,d22,d23],[0,d32,d33]]
/// and diagonal quadratic damping D_q = diag(d11q |u|, d22q |v|, d33q |r|).
/// A vessel is data: the `cybership2` defaults below are the paper's Table 1
/// stand-in (Skjetne, Smogeli and Fossen); m23 = m32 = 0 and no quadratic
/// damping reproduce the paper's diagonal model bit for bit.
#include <string>
#include <vector>

#include "types.h"

namespace vt {

struct VesselParams {
  std::string name{"cybership2"};
  double m11{25.8};    ///< surge mass incl. added mass (kg)
  double m22{33.8};    ///< sway mass incl. added mass (kg)
  double m33{2.76};    ///< yaw inertia incl. added inertia (kg m^2)
  double m23{0.0};     ///< sway-yaw mass coupling m x_g - Y_rdot (kg m)
  double m32{0.0};     ///< yaw-sway mass coupling m x_g - N_vdot (kg m)
  double d11{0.72};    ///< linear surge damping (kg/s)
  double d22{0.8896};  ///< linear sway damping (kg/s)
  double d23{7.25};    ///< sway-yaw coupling damping (kg m/s)
  double d32{0.0313};  ///< yaw-sway coupling damping (kg m/s)
  double d33{1.90};    ///< linear yaw damping (kg m^2/s)
  double d11q{0.0};    ///< quadratic surge damping, force d11q |u| u (kg/m)
  double d22q{0.0};    ///< quadratic sway damping, force d22q |v| v (kg/m)
  double d33q{0.0};    ///< quadratic yaw damping, moment d33q |r| r (kg m^2)
  double length{1.255};  ///< length between perpendiculars (m); sets the gains' time scale
};

/// One named coefficient of a vessel, for codecs, validation and ensemble samplers.
struct VesselCoefficient {
  const char* name;
  double VesselParams::*field;
  const char* unit;
  const char* doc;
};
/// Every numeric field of VesselParams, in declaration order.
const std::vector<VesselCoefficient>& VesselCoefficients();

/// Throws ConfigError("<prefix>.m11", ...) for non-positive masses, a mass
/// matrix that is not positive definite, or non-finite values.
void ValidateVessel(const VesselParams& v, const std::string& prefix);

/// m23 = m32 = 0: M is diagonal and the paper's element-wise formulas apply.
inline bool HasDiagonalMass(const VesselParams& v) { return v.m23 == 0.0 && v.m32 == 0.0; }

/// J(psi): rotation from the body frame {b} to the earth frame {i}, eq. (1).
Mat3 RotationJ(double psi);
/// M = [[m11,0,0],[0,m22,m23],[0,m32,m33]].
Mat3 MassMatrix(const VesselParams& v);
/// M a (element-wise for a diagonal M, so the paper's vessel is unchanged bit for bit).
Vec3 MassTimes(const VesselParams& v, const Vec3& a);
/// M^-1 f (division for a diagonal M; the 2x2 sway-yaw block solved otherwise).
Vec3 MassSolve(const VesselParams& v, const Vec3& f);
/// C(nu) = [[0,0,-(m22 v + m r)],[0,0,m11 u],[m22 v + m r,-m11 u,0]], m = (m23 + m32)/2
/// (skew-symmetric; Fossen's C_RB + C_A for the symmetric part of M).
Mat3 CoriolisMatrix(const VesselParams& v, const Vec3& nu);
/// D = [[d11,0,0],[0,d22,d23],[0,d32,d33]] (linear part only).
Mat3 DampingMatrix(const VesselParams& v);
/// F1(nu) = -M^-1 (C(nu) nu + D nu + D_q(nu) nu), eq. (3).
Vec3 NominalDrift(const VesselParams& v, const Vec3& nu);

/// The paper's vessel: diagonal M and no quadratic damping.
inline bool HasPaperForm(const VesselParams& v) {
  return HasDiagonalMass(v) && v.d11q == 0.0 && v.d22q == 0.0 && v.d33q == 0.0;
}
/// NominalDrift of a vessel with HasPaperForm: the general form without its
/// exact-zero terms (the same values). Inline, so that the step loop's plant
/// stages compute it in registers without a call.
inline Vec3 PaperDrift(const VesselParams& v, const Vec3& nu) {
  const double u = nu(0), vv = nu(1), r = nu(2);
  return Vec3((v.m22 * vv * r - v.d11 * u) / v.m11, (-v.m11 * u * r - v.d22 * vv - v.d23 * r) / v.m22,
              ((v.m11 - v.m22) * u * vv - v.d32 * vv - v.d33 * r) / v.m33);
}
/// dF1/dnu, the Jacobian of eq. (3)'s drift (analytic; eq. (28)'s A2 at nu).
Mat3 NominalDriftJacobian(const VesselParams& v, const Vec3& nu);

}  // namespace vt
