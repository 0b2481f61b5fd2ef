#pragma once
/// The simulated ("true") plant: the vessel of eqs. (1)-(2) with unmodeled
/// dynamics and disturbance applied at acceleration level:
///   eta_dot = J(psi) nu
///   nu_dot  = F1(nu_r) + M^-1 tau + theta F1(nu_r) + M^-1 b(t) + [r v_c, -r u_c, 0]
/// nu is the velocity over ground; nu_r = nu - nu_c the velocity through the
/// water, nu_c = J(psi)^T [V_c cos beta_c, V_c sin beta_c, 0] the irrotational
/// constant current in the body frame, whose body-frame derivative is the last
/// term (Fossen 2021, eqs. 10.138-10.140). Without current nu_r = nu.
/// The paper's eq. (3) writes Xi = theta M^-1 F1; its eq. (45) uses theta F1,
/// which is what this does (docs/model.md).
#include "disturbance.h"
#include "types.h"
#include "vessel.h"

namespace vt {

/// x = [eta; nu] = [x, y, psi, u, v, r].
using PlantState = Vec6;

struct Plant {
  VesselParams vessel;
  Vec3 theta{Vec3::Zero()};  ///< unmodeled-degree coefficients diag(theta_u, theta_v, theta_r)
  DisturbanceSpec disturbance;
};

/// The true unmodeled dynamics theta F1(nu) (acceleration level).
Vec3 UnmodeledDynamics(const Plant& plant, const Vec3& nu);
/// The current's part of the true lumped disturbance at (psi, nu): everything
/// nu_dot has beyond F1(nu) + theta F1(nu) + M^-1 (tau + b); zero without current.
Vec3 CurrentAcceleration(const Plant& plant, double psi, const Vec3& nu);

/// xdot = f(x, tau, b): b is passed in so that callers can evaluate b(t) once per stage time.
PlantState CalcDerivatives(const Plant& plant, const PlantState& x, const Vec3& tau, const Vec3& b);
/// The same with cos psi and sin psi of x given (the simulator's RK4 stages
/// share one sincos, heading_rotation.h).
PlantState CalcDerivatives(const Plant& plant, const PlantState& x, double cos_psi, double sin_psi, const Vec3& tau,
                           const Vec3& b);

/// Whether PaperPlantDerivatives applies: the paper's vessel, no current.
inline bool HasPaperPlant(const Plant& plant) {
  return HasPaperForm(plant.vessel) && plant.disturbance.current.speed == 0.0;
}
/// CalcDerivatives for a plant with HasPaperPlant, the same operations in the
/// same order (the same bits), inline for the simulator's RK4 stages: the
/// four stages a step then run without calls or re-checking the vessel's form.
inline PlantState PaperPlantDerivatives(const Plant& plant, const PlantState& x, double c, double s, const Vec3& tau,
                                        const Vec3& b) {
  const VesselParams& v = plant.vessel;
  const Vec3 nu = x.tail<3>();
  const Vec3 f1 = PaperDrift(v, nu);
  const Vec3 f = tau + b;
  PlantState xdot;
  xdot << c * nu(0) - s * nu(1), s * nu(0) + c * nu(1), nu(2),
      (f1 + plant.theta.cwiseProduct(f1) + Vec3(f(0) / v.m11, f(1) / v.m22, f(2) / v.m33));
  return xdot;
}

}  // namespace vt
