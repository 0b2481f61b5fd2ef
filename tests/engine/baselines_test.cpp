// The three baselines as a user relies on them: they track the reference
// without disturbance, stay bounded within the actuator limits under the
// paper's disturbances, and the integral ones remove a constant offset.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/controller_registry.h"
#include "engine/metrics.h"
#include "engine/simulator.h"

namespace vt {
namespace {

class Baseline : public ::testing::TestWithParam<std::string> {};

SimResult RunAtDefaults(const Scenario& s, const std::string& controller, bool record = false) {
  auto ctl = MakeController({controller, {}, {}});
  SimOptions options;
  options.record = record;
  return Simulate(s, *ctl, options);
}

TEST_P(Baseline, ConvergesToTheReferenceOnCalm) {
  Scenario s = FindScenario("calm");
  s.settle_time = 120.0;
  const Metrics m = RunAtDefaults(s, GetParam()).metrics;
  ASSERT_FALSE(m.diverged);
  EXPECT_LT(m.max_error_after_settle[0], 0.01) << "x (m)";
  EXPECT_LT(m.max_error_after_settle[1], 0.01) << "y (m)";
  EXPECT_LT(m.max_error_after_settle[2], 0.01) << "psi (rad)";
}

TEST_P(Baseline, StaysBoundedWithinTheLimitsOnPaperCase1) {
  const Scenario s = FindScenario("paper-case1");
  const SimResult r = RunAtDefaults(s, GetParam(), true);
  ASSERT_FALSE(r.metrics.diverged);
  const Record& rec = r.record;
  ASSERT_EQ(rec.samples, 30001u);
  double max_position_error = 0.0, max_speed = 0.0;
  for (size_t i = 0; i < rec.samples; ++i) {
    for (int a = 0; a < 3; ++a) {
      const double tau = rec[static_cast<Channel>(kTau1 + a)][i];
      ASSERT_LE(tau, s.tau_max(a)) << "axis " << a << " sample " << i;
      ASSERT_GE(tau, s.tau_min(a)) << "axis " << a << " sample " << i;
      max_speed = std::max(max_speed, std::abs(rec[static_cast<Channel>(kU + a)][i]));
    }
    max_position_error = std::max(max_position_error, std::hypot(rec[kX][i] - rec[kXd][i], rec[kY][i] - rec[kYd][i]));
  }
  EXPECT_LT(max_position_error, 1.0);  // starts at 0.71 m from the reference
  EXPECT_LT(max_speed, 1.0);
  EXPECT_LT(r.metrics.max_error_after_settle[0], 0.05);
  EXPECT_LT(r.metrics.max_error_after_settle[1], 0.05);
}

TEST_P(Baseline, StaysBoundedOnPaperCase2) {
  const Metrics m = RunAtDefaults(FindScenario("paper-case2"), GetParam()).metrics;
  ASSERT_FALSE(m.diverged);
  for (int a = 0; a < 3; ++a) EXPECT_LT(m.max_error_after_settle[a], 0.5) << "axis " << a;
}

INSTANTIATE_TEST_SUITE_P(Study, Baseline, ::testing::Values("backstepping", "adsmc", "pid"));

class IntegralBaseline : public ::testing::TestWithParam<std::string> {};

TEST_P(IntegralBaseline, RemovesAConstantBodyFrameDisturbance) {
  Scenario s = FindScenario("calm");
  s.reference.kind = ReferenceSpec::Kind::kPoint;  // station keeping: b stays fixed in the earth frame too
  s.eta0 = Vec3(0.2, -0.2, 0.1);
  s.disturbance.axes[0].constant = 2.0;
  s.disturbance.axes[1].constant = -1.5;
  s.disturbance.axes[2].constant = 0.5;
  s.settle_time = 250.0;
  const Metrics m = RunAtDefaults(s, GetParam()).metrics;
  ASSERT_FALSE(m.diverged);
  for (int a = 0; a < 3; ++a) EXPECT_LT(m.max_error_after_settle[a], 1e-3) << "axis " << a;
}

INSTANTIATE_TEST_SUITE_P(Study, IntegralBaseline, ::testing::Values("backstepping", "pid"));

TEST(Adsmc, SwitchingGainGrowsUnderDisturbanceAndStaysWithinItsBound) {
  const Scenario s = FindScenario("paper-case2");
  auto ctl = MakeController({"adsmc", {}, {}});
  const SimResult r = Simulate(s, *ctl);
  const Record& rec = r.record;
  const size_t last = rec.samples - 1;
  for (int a = 0; a < 3; ++a) {
    const auto& k = rec[static_cast<Channel>(kOmegaHat1 + a)];
    EXPECT_EQ(k.front(), 0.0);
    EXPECT_GT(k[last], 0.1) << "axis " << a;
    EXPECT_LE(*std::max_element(k.begin(), k.end()), 10.0) << "axis " << a;
    EXPECT_TRUE(std::is_sorted(k.begin(), k.end())) << "the gain only grows";
  }
}

TEST(Adsmc, BoundaryLayerShrinksChatteringAgainstANarrowOne) {
  const Scenario s = FindScenario("paper-case1");
  auto wide = MakeController({"adsmc", {}, {}});
  auto narrow = MakeController({"adsmc", {{"phi_1", 1e-4}, {"phi_2", 1e-4}, {"phi_3", 1e-4}}, {}});
  SimOptions options;
  options.record = false;
  const Metrics mw = Simulate(s, *wide, options).metrics;
  const Metrics mn = Simulate(s, *narrow, options).metrics;
  for (int a = 0; a < 3; ++a) EXPECT_LT(mw.total_variation[a], mn.total_variation[a]) << "axis " << a;
}

}  // namespace
}  // namespace vt

namespace vt {
namespace {

// The backstepping design's Lyapunov function, rebuilt from the record:
// V = z1'z1/2 + z0'KI z0/2 + z2'z2/2 must fall at exactly
// V_dot = -z1'K1 z1 - z2'K2 z2 on the nominal plant. A wrong sign or a missing
// term in the analytic alpha_dot or in the coupling term adds a cross term
// z1'z2 to the rate, and V(t) drifts from V(0) + int V_dot dt.
TEST(Backstepping, LyapunovFunctionFallsAtTheDesignedRateOnTheNominalPlant) {
  Scenario s = FindScenario("calm");
  s.reference.rate = 0.1;             // a brisker turn than the paper's, so S(r) terms matter
  s.eta0 = Vec3(0.02, -0.02, 0.01);  // small enough that nothing saturates,
  s.nu0 = Vec3(0.25, 0.0, 0.1);      // moving with the reference (J^T eta_d_dot at t = 0)
  s.T = 30.0;
  s.h = 0.001;  // the zero-order hold's deviation from continuous time shrinks with h
  // Fixed gains, so the check does not move with tlc's defaults.
  const std::map<std::string, double> gains = {{"k1_1", 2.0}, {"k1_2", 2.0}, {"k1_3", 2.0}, {"ki_1", 1.0},
                                               {"ki_2", 1.0}, {"ki_3", 1.0}, {"k2_1", 4.0}, {"k2_2", 4.0},
                                               {"k2_3", 4.0}};
  auto ctl = MakeController({"backstepping", gains, {}});
  const SimResult r = Simulate(s, *ctl);
  ASSERT_EQ(r.metrics.saturated_fraction, (Axis3{0.0, 0.0, 0.0}));
  const ParamValues p = ParamValues::Resolve(FindController("backstepping").schema, gains);
  const Vec3 k1(p.Get("k1_1"), p.Get("k1_2"), p.Get("k1_3"));
  const Vec3 ki(p.Get("ki_1"), p.Get("ki_2"), p.Get("ki_3"));
  const Vec3 k2(p.Get("k2_1"), p.Get("k2_2"), p.Get("k2_3"));
  const Record& rec = r.record;
  Vec3 z0 = Vec3::Zero();
  std::vector<double> v, designed_rate;
  for (size_t i = 0; i < rec.samples; ++i) {
    const Vec3 eta(rec[kX][i], rec[kY][i], rec[kPsi][i]);
    const Vec3 e = -TrackingError(Vec3(rec[kXd][i], rec[kYd][i], rec[kPsid][i]), eta);
    const Vec3 z1 = RotationJ(eta(2)).transpose() * e;
    const Vec3 z2 = Vec3(rec[kU][i], rec[kV][i], rec[kR][i]) - Vec3(rec[kUc][i], rec[kVc][i], rec[kRc][i]);
    v.push_back(0.5 * (z1.squaredNorm() + z0.dot(ki.cwiseProduct(z0)) + z2.squaredNorm()));
    designed_rate.push_back(-(z1.dot(k1.cwiseProduct(z1)) + z2.dot(k2.cwiseProduct(z2))));
    z0 += z1 * s.h;  // the controller's own integration
  }
  // V(t) - V(0) against the integral of the designed rate (trapezoid rule).
  double worst = 0.0, integral = 0.0;
  for (size_t i = 1; i < v.size(); ++i) {
    integral += 0.5 * s.h * (designed_rate[i - 1] + designed_rate[i]);
    worst = std::max(worst, std::abs(v[i] - v.front() - integral) / v.front());
  }
  EXPECT_LT(worst, 0.005) << "V(t) - V(0) against int -z1'K1 z1 - z2'K2 z2 dt, relative to V(0) (0.0023 measured)";
  EXPECT_LT(v.back(), 0.05 * v.front());
}

}  // namespace
}  // namespace vt
