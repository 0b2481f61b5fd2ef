#include <gtest/gtest.h>

#include <random>

#include "engine/plant.h"
#include "engine/rk4.h"

namespace vt {
namespace {


TEST(Plant, DerivativeMatchesHandComputedValue) {
  Plant p{VesselParams{}, Vec3(0.6, 0.6, 0.6), NoDisturbance()};
  PlantState x;
  x << 1.0, 2.0, 0.3, 0.4, -0.2, 0.1;
  const Vec3 tau(1.0, -2.0, 0.5), b(0.3, 0.2, -0.1);
  const PlantState xd = CalcDerivatives(p, x, tau, b);
  const VesselParams v;
  const double u = 0.4, vv = -0.2, r = 0.1, c = std::cos(0.3), s = std::sin(0.3);
  EXPECT_NEAR(xd(0), c * u - s * vv, 1e-15);
  EXPECT_NEAR(xd(1), s * u + c * vv, 1e-15);
  EXPECT_NEAR(xd(2), r, 1e-15);
  // M nu_dot = -(C nu + D nu)(1 + theta) + tau + b, written out by hand.
  const double f1 = (v.m22 * vv * r - v.d11 * u) / v.m11;
  const double f2 = (-v.m11 * u * r - v.d22 * vv - v.d23 * r) / v.m22;
  const double f3 = ((v.m11 - v.m22) * u * vv - v.d32 * vv - v.d33 * r) / v.m33;
  EXPECT_NEAR(xd(3), 1.6 * f1 + (1.0 + 0.3) / v.m11, 1e-14);
  EXPECT_NEAR(xd(4), 1.6 * f2 + (-2.0 + 0.2) / v.m22, 1e-14);
  EXPECT_NEAR(xd(5), 1.6 * f3 + (0.5 - 0.1) / v.m33, 1e-14);
  // And the same through the matrices of eq. (2).
  const Vec3 nu(u, vv, r);
  const Vec3 f = -MassMatrix(v).inverse() * (CoriolisMatrix(v, nu) * nu + DampingMatrix(v) * nu);
  EXPECT_NEAR(f(0), f1, 1e-14);
  EXPECT_NEAR(f(1), f2, 1e-14);
  EXPECT_NEAR(f(2), f3, 1e-14);
}

TEST(Plant, InlinePaperStagesEqualCalcDerivativesBitForBit) {
  Plant p{VesselParams{}, Vec3(0.3, -0.2, 0.5), NoDisturbance()};
  ASSERT_TRUE(HasPaperPlant(p));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> any(-3.0, 3.0);
  for (int k = 0; k < 2000; ++k) {
    PlantState x;
    for (int i = 0; i < 6; ++i) x(i) = any(rng);
    const Vec3 tau(any(rng), any(rng), any(rng)), b(any(rng), any(rng), any(rng));
    const double c = std::cos(x(2)), s = std::sin(x(2));
    const PlantState want = CalcDerivatives(p, x, c, s, tau, b), got = PaperPlantDerivatives(p, x, c, s, tau, b);
    for (int i = 0; i < 6; ++i) ASSERT_EQ(got(i), want(i)) << "k " << k << " i " << i;
  }
  p.vessel.m23 = 0.5;  // a coupled mass matrix, or a current, takes the general path
  EXPECT_FALSE(HasPaperPlant(p));
  p.vessel.m23 = 0.0;
  p.disturbance.current.speed = 0.2;
  EXPECT_FALSE(HasPaperPlant(p));
}

TEST(Plant, CoriolisIsSkewSymmetric) {
  const Mat3 c = CoriolisMatrix(VesselParams{}, Vec3(0.7, -0.3, 0.2));
  EXPECT_LT((c + c.transpose()).norm(), 1e-15);
}

TEST(Plant, DriftJacobianMatchesFiniteDifferences) {
  const VesselParams v;
  const Vec3 nu(0.3, -0.1, 0.05);
  const Mat3 a = NominalDriftJacobian(v, nu);
  for (int j = 0; j < 3; ++j) {
    Vec3 dp = nu, dm = nu;
    dp(j) += 1e-6;
    dm(j) -= 1e-6;
    const Vec3 col = (NominalDrift(v, dp) - NominalDrift(v, dm)) / 2e-6;
    EXPECT_LT((col - a.col(j)).norm(), 1e-8) << "column " << j;
  }
}

TEST(Plant, KineticEnergyConservedWithoutDamping) {
  VesselParams v;
  v.d11 = v.d22 = v.d23 = v.d32 = v.d33 = 0.0;
  const Plant p{v, Vec3::Zero(), NoDisturbance()};
  PlantState x;
  x << 0, 0, 0, 0.5, 0.2, 0.1;
  const Mat3 m = MassMatrix(v);
  auto energy = [&](const PlantState& s) { return 0.5 * s.tail<3>().dot(m * s.tail<3>()); };
  const double e0 = energy(x);
  const auto f = [&](double, const PlantState& s) { return CalcDerivatives(p, s, Vec3::Zero(), Vec3::Zero()); };
  for (int k = 0; k < 10000; ++k) x = Rk4Step(f, k * 0.01, x, 0.01);
  EXPECT_LT(std::abs(energy(x) - e0) / e0, 1e-8);
}

TEST(Rk4, HalvingTheStepDividesTheErrorBySixteen) {
  const Plant p{VesselParams{}, Vec3(0.6, 0.6, 0.6), PaperDisturbance(1.0)};
  PlantState x0;
  x0 << 0.5, 0.5, 0.5, 0.3, 0.1, 0.2;
  const Vec3 tau(2.0, 1.0, 0.5);
  const auto f = [&](double t, const PlantState& s) { return CalcDerivatives(p, s, tau, EvalDisturbance(p.disturbance, t)); };
  auto run = [&](double h) {
    PlantState x = x0;
    const long n = std::lround(5.0 / h);
    for (long k = 0; k < n; ++k) x = Rk4Step(f, k * h, x, h);
    return x;
  };
  const PlantState ref = run(0.001);
  const double e1 = (run(0.1) - ref).norm();
  const double e2 = (run(0.05) - ref).norm();
  const double ratio = e1 / e2;
  EXPECT_GT(ratio, 12.0);
  EXPECT_LT(ratio, 20.0);
}

}  // namespace
}  // namespace vt

namespace vt {
namespace {

TEST(Disturbance, GeneratorAgreesWithTheDefinitionAtEveryStageTime) {
  const DisturbanceSpec d = PaperDisturbance(10.0);
  const double h = 0.01;
  const DisturbanceGenerator gen(d, h);
  for (double t : {0.0, 0.37, 12.5, 299.99, 1234.5}) {
    const StageDisturbance b = gen.Stages(t);
    EXPECT_LT((b.start - EvalDisturbance(d, t)).norm(), 1e-13);
    EXPECT_LT((b.mid - EvalDisturbance(d, t + 0.5 * h)).norm(), 1e-13);
    EXPECT_LT((b.end - EvalDisturbance(d, t + h)).norm(), 1e-13);
  }
}

TEST(Disturbance, PaperCaseOneMatchesEquation66) {
  const double t = 7.0;
  const Vec3 b = EvalDisturbance(PaperDisturbance(1.0), t);
  EXPECT_DOUBLE_EQ(b(0), 0.5 + 0.1 * std::sin(0.2 * t) + 0.3 * std::cos(0.1 * t));
  EXPECT_DOUBLE_EQ(b(1), 0.5 + 0.2 * std::sin(0.2 * t) + 0.2 * std::cos(0.4 * t));
  EXPECT_DOUBLE_EQ(b(2), 0.5 + 0.1 * std::sin(0.1 * t) + 0.1 * std::cos(0.2 * t));
}

}  // namespace
}  // namespace vt
