#pragma once
/// The 3-DOF surface-vessel model of the paper, eqs. (1)-(3):
///   eta_dot = J(psi) nu
///   M nu_dot + C(nu) nu + D nu = tau + Xi(nu) + b(t)
/// A vessel is data: the `cybership2` defaults below are the paper's Table 1
/// stand-in (Skjetne, Smogeli and Fossen), which users copy and edit.
#include <string>

#include "types.h"

namespace vt {

struct VesselParams {
  std::string name{"cybership2"};
  double m11{25.8};    ///< surge mass incl. added mass (kg)
  double m22{33.8};    ///< sway mass incl. added mass (kg)
  double m33{2.76};    ///< yaw inertia incl. added inertia (kg m^2)
  double d11{0.72};    ///< linear surge damping (kg/s)
  double d22{0.8896};  ///< linear sway damping (kg/s)
  double d23{7.25};    ///< sway-yaw coupling damping (kg m/s)
  double d32{0.0313};  ///< yaw-sway coupling damping (kg m/s)
  double d33{1.90};    ///< linear yaw damping (kg m^2/s)
};

/// Throws ConfigError("<prefix>.m11", ...) for non-positive masses or non-finite values.
void ValidateVessel(const VesselParams& v, const std::string& prefix);

/// J(psi): rotation from the body frame {b} to the earth frame {i}, eq. (1).
Mat3 RotationJ(double psi);
/// M = diag(m11, m22, m33).
Mat3 MassMatrix(const VesselParams& v);
/// C(nu) = [[0,0,-m22 v],[0,0,m11 u],[m22 v,-m11 u,0]] (skew-symmetric).
Mat3 CoriolisMatrix(const VesselParams& v, const Vec3& nu);
/// D = [[d11,0,0],[0,d22,d23],[0,d32,d33]].
Mat3 DampingMatrix(const VesselParams& v);
/// F1(nu) = -M^-1 (C(nu) nu + D nu), eq. (3).
Vec3 NominalDrift(const VesselParams& v, const Vec3& nu);
/// dF1/dnu, the Jacobian of eq. (3)'s drift (analytic; eq. (28)'s A2 at nu).
Mat3 NominalDriftJacobian(const VesselParams& v, const Vec3& nu);

}  // namespace vt
