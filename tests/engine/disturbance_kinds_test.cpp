#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/config_error.h"
#include "engine/controller_registry.h"
#include "engine/disturbance.h"
#include "engine/simulator.h"

namespace vt {
namespace {

DisturbanceSpec GaussMarkov(std::uint64_t seed) {
  DisturbanceSpec d;
  d.gauss_markov.sigma = Vec3(2.0, 1.0, 0.5);
  d.gauss_markov.time_constant = Vec3(10.0, 20.0, 5.0);
  d.gauss_markov.seed = seed;
  return d;
}

TEST(DisturbanceKinds, GaussMarkovIsReproducibleAndSeeded) {
  const DisturbanceGenerator a(GaussMarkov(7), 0.01, 100.0), b(GaussMarkov(7), 0.01, 100.0),
      c(GaussMarkov(8), 0.01, 100.0);
  double diff = 0.0;
  for (double t = 0.0; t < 100.0; t += 0.37) {
    EXPECT_EQ(a.At(t), b.At(t));
    diff += (a.At(t) - c.At(t)).norm();
  }
  EXPECT_GT(diff, 10.0);
}

TEST(DisturbanceKinds, GaussMarkovHasItsStandardDeviationAndCorrelationTime) {
  const double horizon = 20000.0;
  const DisturbanceGenerator g(GaussMarkov(3), 0.01, horizon);
  const double dt = 0.5;
  std::vector<double> x;
  for (double t = 0.0; t < horizon; t += dt) x.push_back(g.At(t)(0));
  double mean = 0.0, var = 0.0;
  for (double v : x) mean += v / x.size();
  for (double v : x) var += (v - mean) * (v - mean) / x.size();
  // 2000 correlation times: the sample std is within ~4 % of sigma = 2 (1-sigma error ~1.6 %).
  EXPECT_NEAR(std::sqrt(var), 2.0, 0.1);
  const size_t lag = static_cast<size_t>(10.0 / dt);  // one T_c
  double cov = 0.0;
  for (size_t i = 0; i + lag < x.size(); ++i) cov += (x[i] - mean) * (x[i + lag] - mean) / (x.size() - lag);
  EXPECT_NEAR(cov / var, std::exp(-1.0), 0.06);
}

TEST(DisturbanceKinds, StagesAgreeWithAtForEveryKind) {
  DisturbanceSpec d = GaussMarkov(5);
  d.axes = PaperDisturbance(1.0).axes;
  d.waves.hs = 2.0;
  d.waves.tp = 6.0;
  d.waves.gain = Vec3(100.0, 50.0, 10.0);
  const double h = 0.01;
  const DisturbanceGenerator g(d, h, 50.0);
  for (double t = 0.0; t < 50.0; t += 1.37) {
    const StageDisturbance s = g.Stages(t);
    EXPECT_LT((s.start - g.At(t)).norm(), 1e-9);
    EXPECT_LT((s.mid - g.At(t + 0.5 * h)).norm(), 1e-9);
    EXPECT_LT((s.end - g.At(t + h)).norm(), 1e-9);
  }
}

TEST(DisturbanceKinds, JonswapIntegratesToTheSignificantWaveHeight) {
  // m0 = int S dw = H_s^2 / 16 (to the ~1 % of the A_gamma normalisation).
  for (double gamma : {1.0, 3.3}) {
    double m0 = 0.0;
    const double dw = 1e-4;
    for (double w = dw; w < 20.0; w += dw) m0 += Jonswap(w, 3.0, 9.0, gamma) * dw;
    EXPECT_NEAR(m0, 9.0 / 16.0, 0.02 * 9.0 / 16.0) << gamma;
  }
}

TEST(DisturbanceKinds, WaveLoadsHaveTheSpectrumsVarianceAndSeededPhases) {
  DisturbanceSpec d;
  d.waves = {2.0, 6.0, 3.3, 40, Vec3(10.0, 0.0, 1.0), 11};
  const DisturbanceGenerator g(d, 0.01, 0.0);
  // The sum of sinusoids' variance is sum a_i^2 / 2 = the band's part of H_s^2 / 16.
  double var = 0.0, mean = 0.0;
  const double horizon = 20000.0, dt = 0.1;
  long n = 0;
  for (double t = 0.0; t < horizon; t += dt, ++n) {
    const Vec3 b = g.At(t);
    mean += b(0);
    var += b(0) * b(0);
    EXPECT_EQ(b(1), 0.0);
  }
  mean /= n;
  var = var / n - mean * mean;
  EXPECT_NEAR(var / 100.0, 4.0 / 16.0, 0.05 * 4.0 / 16.0);
  DisturbanceSpec other = d;
  other.waves.seed = 12;
  const DisturbanceGenerator h(other, 0.01, 0.0);
  EXPECT_NE(g.At(3.0)(0), h.At(3.0)(0));
  EXPECT_EQ(g.At(3.0), DisturbanceGenerator(d, 0.01, 0.0).At(3.0));
}

TEST(DisturbanceKinds, ADriftingVesselEndsUpMovingWithTheCurrent) {
  Scenario s = FindScenario("calm");
  s.theta.setZero();
  s.disturbance.current = {0.1, 2.0};
  s.T = 200.0;
  auto ctl = MakeController({"open_loop", {}, {}});
  const SimResult r = Simulate(s, *ctl);
  const Vec3 eta_dot = RotationJ(r.final_state(2)) * r.final_state.tail<3>();
  EXPECT_NEAR(eta_dot(0), 0.1 * std::cos(2.0), 1e-3);
  EXPECT_NEAR(eta_dot(1), 0.1 * std::sin(2.0), 1e-3);
  // The recorded true disturbance is what the dynamics add beyond F1(nu) + M^-1 tau:
  // at rest at t = 0, nu_r = -nu_c and d = -M^-1 (C(nu_r) nu_r + D nu_r).
  const Vec3 nu_c = RotationJ(s.eta0(2)).transpose() * Vec3(0.1 * std::cos(2.0), 0.1 * std::sin(2.0), 0.0);
  const Vec3 nu_r = -nu_c;
  const Vec3 expected = -MassMatrix(s.vessel).inverse() *
                        (CoriolisMatrix(s.vessel, nu_r) * nu_r + DampingMatrix(s.vessel) * nu_r);
  EXPECT_NEAR(r.record[kD1][0], expected(0), 1e-12);
  EXPECT_NEAR(r.record[kD2][0], expected(1), 1e-12);
  EXPECT_NEAR(r.record[kD3][0], expected(2), 1e-12);
}

TEST(DisturbanceKinds, BadValuesNameTheirField) {
  DisturbanceSpec d;
  d.gauss_markov.time_constant(1) = 0.0;
  try {
    ValidateDisturbance(d, "scenario.disturbance");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "scenario.disturbance.gauss_markov.time_constant[1]");
  }
  d = {};
  d.waves.components = 0;
  EXPECT_THROW(ValidateDisturbance(d, "d"), ConfigError);
  d = {};
  d.current.speed = -1.0;
  EXPECT_THROW(ValidateDisturbance(d, "d"), ConfigError);
}

TEST(ModelError, EveryControllerUsesTheModelItIsGivenAndThePlantIsUnchanged) {
  Scenario s = FindScenario("paper-case1");
  s.T = 20.0;
  Scenario wrong = s;
  VesselParams model = s.vessel;
  model.m11 *= 1.2;
  model.m22 *= 1.2;
  model.m33 *= 1.2;
  wrong.controller_vessel = model;
  for (const char* name : {"tlc", "backstepping", "adsmc"}) {
    auto a = MakeController({name, {}, {}});
    auto b = MakeController({name, {}, {}});
    const SimResult ra = Simulate(s, *a), rb = Simulate(wrong, *b);
    // Same first sample state, different control: the controller saw another M.
    EXPECT_EQ(ra.record[kX][0], rb.record[kX][0]) << name;
    EXPECT_NE(ra.record[kTauO1][0], rb.record[kTauO1][0]) << name;
    // The true disturbance (plant) is the same M^-1 b at t = 0.
    EXPECT_EQ(ra.record[kD1][0], rb.record[kD1][0]) << name;
  }
  // pid has no model inside, but its default gains are placed on the model it is given.
  auto pa = MakeController({"pid", {}, {}}, s);
  auto pb = MakeController({"pid", {}, {}}, wrong);
  const SimResult qa = Simulate(s, *pa), qb = Simulate(wrong, *pb);
  EXPECT_EQ(qa.record[kX][0], qb.record[kX][0]);
  EXPECT_NE(qa.record[kTauO1][0], qb.record[kTauO1][0]);
  // An open loop is blind to either model: identical runs prove the plant ignores controller_vessel.
  auto a = MakeController({"open_loop", {{"tau_u", 1.0}}, {}});
  auto b = MakeController({"open_loop", {{"tau_u", 1.0}}, {}});
  EXPECT_EQ(Simulate(s, *a).final_state, Simulate(wrong, *b).final_state);
}

}  // namespace
}  // namespace vt
