#include "plant.h"

#include <cmath>

namespace vt {

Vec3 UnmodeledDynamics(const Plant& plant, const Vec3& nu) {
  return plant.theta.cwiseProduct(NominalDrift(plant.vessel, nu));
}


namespace {

/// nu_c in the body frame at heading (cos psi, sin psi).
Vec3 BodyCurrent(const CurrentSpec& current, double c, double s) {
  const double vx = current.speed * std::cos(current.direction), vy = current.speed * std::sin(current.direction);
  return Vec3(c * vx + s * vy, -s * vx + c * vy, 0.0);
}

/// d/dt of the body-frame current seen from the rotating body: [r v_c, -r u_c, 0].
Vec3 CurrentRotation(const Vec3& nu_c, double r) { return Vec3(r * nu_c(1), -r * nu_c(0), 0.0); }

}  // namespace

Vec3 CurrentAcceleration(const Plant& plant, double psi, const Vec3& nu) {
  if (plant.disturbance.current.speed == 0.0) return Vec3::Zero();
  const Vec3 nu_c = BodyCurrent(plant.disturbance.current, std::cos(psi), std::sin(psi));
  const Vec3 one_theta = Vec3::Ones() + plant.theta;
  const Vec3 drift_gap = NominalDrift(plant.vessel, nu - nu_c) - NominalDrift(plant.vessel, nu);
  return one_theta.cwiseProduct(drift_gap) + CurrentRotation(nu_c, nu(2));
}

PlantState CalcDerivatives(const Plant& plant, const PlantState& x, const Vec3& tau, const Vec3& b) {
  return CalcDerivatives(plant, x, std::cos(x(2)), std::sin(x(2)), tau, b);
}

PlantState CalcDerivatives(const Plant& plant, const PlantState& x, double c, double s, const Vec3& tau,
                           const Vec3& b) {
  const VesselParams& v = plant.vessel;
  const Vec3 nu = x.tail<3>();
  PlantState xdot;
  xdot(0) = c * nu(0) - s * nu(1);
  xdot(1) = s * nu(0) + c * nu(1);
  xdot(2) = nu(2);
  if (plant.disturbance.current.speed == 0.0) {
    const Vec3 f1 = NominalDrift(v, nu);
    xdot.tail<3>() = f1 + plant.theta.cwiseProduct(f1) + MassSolve(v, tau + b);
  } else {
    const Vec3 nu_c = BodyCurrent(plant.disturbance.current, c, s);
    const Vec3 f1 = NominalDrift(v, nu - nu_c);
    xdot.tail<3>() = f1 + plant.theta.cwiseProduct(f1) + MassSolve(v, tau + b) + CurrentRotation(nu_c, nu(2));
  }
  return xdot;
}

}  // namespace vt
