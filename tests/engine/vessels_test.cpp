#include <gtest/gtest.h>

#include "engine/config_error.h"
#include "engine/plant.h"
#include "engine/vessels.h"

namespace vt {
namespace {

PlantState State() {
  PlantState x;
  x << 1.0, 2.0, 0.3, 0.8, -0.2, 0.1;
  return x;
}

// nu_dot computed by hand (tests/engine: a separate script solving
// M nu_dot = tau + b - C(nu) nu - D nu - D_q(nu) nu with the 2x2 sway-yaw
// inverse written out) for x = (1, 2, 0.3, 0.8, -0.2, 0.1), tau = (50, 10, -5), b = (3, -2, 1).
TEST(Vessels, OtterDerivativeMatchesHandComputedValue) {
  const Plant p{FindVessel("otter").params, Vec3::Zero(), NoDisturbance()};
  const PlantState xd = CalcDerivatives(p, State(), Vec3(50, 10, -5), Vec3(3, -2, 1));
  EXPECT_NEAR(xd(3), -0.1423514137824563, 1e-12);
  EXPECT_NEAR(xd(4), 0.2680806455343555, 1e-12);
  EXPECT_NEAR(xd(5), -0.11916130031451225, 1e-12);
  EXPECT_NEAR(xd(0), std::cos(0.3) * 0.8 + std::sin(0.3) * 0.2, 1e-15);
}

TEST(Vessels, OtterWithThetaAndCurrentMatchesHandComputedValue) {
  DisturbanceSpec d;
  d.current = {0.4, 1.0};
  const Plant p{FindVessel("otter").params, Vec3::Constant(0.5), d};
  const PlantState xd = CalcDerivatives(p, State(), Vec3(50, 10, -5), Vec3(3, -2, 1));
  EXPECT_NEAR(xd(3), -0.1549043950341974, 1e-12);
  EXPECT_NEAR(xd(4), 1.0852352059940615, 1e-12);
  EXPECT_NEAR(xd(5), -0.14458542537839567, 1e-12);
}

TEST(Vessels, SupplyDerivativeMatchesHandComputedValue) {
  const Plant p{FindVessel("supply").params, Vec3::Zero(), NoDisturbance()};
  PlantState x;
  x << 0.0, 0.0, 0.0, 1.0, 0.3, 0.01;
  const PlantState xd = CalcDerivatives(p, x, Vec3(1e5, 5e4, 1e6), Vec3::Zero());
  EXPECT_NEAR(xd(3), 0.007916589583407251, 1e-15);
  EXPECT_NEAR(xd(4), -0.009189326231147281, 1e-15);
  EXPECT_NEAR(xd(5), -0.0008969951388062078, 1e-16);
}

// The same equation in matrix form: M nu_dot + C(nu) nu + D nu + D_q(nu) nu = tau + b.
TEST(Vessels, EveryVesselSatisfiesTheMatrixEquation) {
  for (const std::string& name : VesselNames()) {
    const VesselParams v = FindVessel(name).params;
    const Plant p{v, Vec3::Zero(), NoDisturbance()};
    const Vec3 nu(0.8, -0.2, 0.1), tau(50, 10, -5), b(3, -2, 1);
    const PlantState xd = CalcDerivatives(p, State(), tau, b);
    const Vec3 quad(v.d11q * std::abs(nu(0)) * nu(0), v.d22q * std::abs(nu(1)) * nu(1),
                    v.d33q * std::abs(nu(2)) * nu(2));
    const Vec3 residual = MassMatrix(v) * xd.tail<3>() + CoriolisMatrix(v, nu) * nu + DampingMatrix(v) * nu + quad -
                          (tau + b);
    EXPECT_LT(residual.norm(), 1e-9 * (tau + b).norm() * (1.0 + v.m33)) << name;
    const Mat3 c = CoriolisMatrix(v, Vec3(0.7, -0.3, 0.2));
    EXPECT_LT((c + c.transpose()).norm(), 1e-6) << name;
    EXPECT_NO_THROW(ValidateVessel(v, "vessel")) << name;
    const VesselPreset preset = FindVessel(name);
    EXPECT_TRUE((preset.tau_max.array() > 0.0).all() && (preset.tau_min.array() < 0.0).all()) << name;
    EXPECT_FALSE(preset.source.empty()) << name;
  }
}

TEST(Vessels, DriftJacobianMatchesFiniteDifferencesWithCouplingAndQuadraticDamping) {
  for (const std::string& name : VesselNames()) {
    const VesselParams v = FindVessel(name).params;
    const Vec3 nu(0.9, -0.3, 0.07);
    const Mat3 a = NominalDriftJacobian(v, nu);
    for (int j = 0; j < 3; ++j) {
      Vec3 dp = nu, dm = nu;
      dp(j) += 1e-6;
      dm(j) -= 1e-6;
      const Vec3 col = (NominalDrift(v, dp) - NominalDrift(v, dm)) / 2e-6;
      EXPECT_LT((col - a.col(j)).norm(), 1e-7 * (1.0 + a.col(j).norm())) << name << " column " << j;
    }
  }
}

TEST(Vessels, MassSolveInvertsMassTimes) {
  for (const std::string& name : VesselNames()) {
    const VesselParams v = FindVessel(name).params;
    const Vec3 a(0.3, -1.2, 0.05);
    EXPECT_LT((MassSolve(v, MassTimes(v, a)) - a).norm(), 1e-12) << name;
    EXPECT_LT((MassTimes(v, a) - MassMatrix(v) * a).norm(), 1e-6 * MassTimes(v, a).norm()) << name;
  }
}

TEST(Vessels, RejectsASingularMassMatrixAndUnknownNames) {
  VesselParams v = FindVessel("otter").params;
  v.m23 = v.m32 = std::sqrt(v.m22 * v.m33);
  try {
    ValidateVessel(v, "scenario.vessel");
    FAIL() << "singular M accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "scenario.vessel.m23");
  }
  v = FindVessel("otter").params;
  v.d22q = -1.0;
  EXPECT_THROW(ValidateVessel(v, "vessel"), ConfigError);
  EXPECT_THROW(FindVessel("titanic"), ConfigError);
}

}  // namespace
}  // namespace vt
