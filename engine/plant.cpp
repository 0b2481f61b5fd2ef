#include "plant.h"

#include <cmath>

namespace vt {

Vec3 UnmodeledDynamics(const Plant& plant, const Vec3& nu) {
  return plant.theta.cwiseProduct(NominalDrift(plant.vessel, nu));
}

Vec3 DisturbanceAcceleration(const Plant& plant, const Vec3& b) {
  const VesselParams& v = plant.vessel;
  return Vec3(b(0) / v.m11, b(1) / v.m22, b(2) / v.m33);
}

PlantState CalcDerivatives(const Plant& plant, const PlantState& x, const Vec3& tau, const Vec3& b) {
  const VesselParams& v = plant.vessel;
  const Vec3 nu = x.tail<3>();
  const double c = std::cos(x(2)), s = std::sin(x(2));
  const Vec3 f1 = NominalDrift(v, nu);
  PlantState xdot;
  xdot(0) = c * nu(0) - s * nu(1);
  xdot(1) = s * nu(0) + c * nu(1);
  xdot(2) = nu(2);
  xdot.tail<3>() = f1 + plant.theta.cwiseProduct(f1) +
                   Vec3((tau(0) + b(0)) / v.m11, (tau(1) + b(1)) / v.m22, (tau(2) + b(2)) / v.m33);
  return xdot;
}

}  // namespace vt
