// The three baselines as a user relies on them: they track the reference
// without disturbance, stay bounded within the actuator limits under the
// paper's disturbances, and the integral ones remove a constant offset.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/controller_registry.h"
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
