#include <gtest/gtest.h>

#include <cstdio>

#include "engine/controller_registry.h"
#include "engine/simulator.h"

namespace vt {
namespace {

constexpr const char* kControllers[] = {"tlc", "pid", "backstepping", "adsmc"};
/// The stated bound: no axis of a default run saturates more than this fraction of its steps.
constexpr double kMaxSaturatedFraction = 0.10;

double Sum(const Axis3& a) { return a[0] + a[1] + a[2]; }
double Max(const Axis3& a) { return std::max({a[0], a[1], a[2]}); }

// The study's context gives the study's defaults, bit for bit, for every controller.
TEST(DefaultGains, PaperScenariosKeepTheStudysDefaults) {
  for (const std::string& scenario : {std::string("paper-case1"), std::string("paper-case2"), std::string("calm")}) {
    const Scenario s = FindScenario(scenario);
    for (const ControllerInfo& info : Controllers()) {
      const ParamSchema derived = info.schema_for(GainContextFor(s));
      ASSERT_EQ(derived.size(), info.schema.size());
      for (size_t i = 0; i < derived.size(); ++i) {
        EXPECT_EQ(derived[i].default_value, info.schema[i].default_value) << info.name << " " << derived[i].name;
        EXPECT_EQ(derived[i].min, info.schema[i].min) << info.name << " " << derived[i].name;
        EXPECT_EQ(derived[i].max, info.schema[i].max) << info.name << " " << derived[i].name;
      }
    }
  }
}

// Defaults follow the vessel: a longer vessel gets slower loops, a heavier one larger gains.
TEST(DefaultGains, FollowTheControllerModel) {
  Scenario s = FindScenario("supply-waypoints");
  const ParamValues pid = ResolveParams({"pid", {}, {}}, s);
  const ParamValues tlc = ResolveParams({"tlc", {}, {}}, s);
  EXPECT_NEAR(tlc.Get("omega_11"), 1.0 / std::sqrt(76.2 / 1.255), 1e-12);
  EXPECT_GT(pid.Get("kp_1"), 1e5);
  // r1 from the reference's 1 m/s.
  EXPECT_NEAR(tlc.Get("r1"), 100.0, 1.0);
  // The controller's model, not the plant's, sets them.
  VesselParams model = s.vessel;
  model.m11 *= 1.2;
  s.controller_vessel = model;
  EXPECT_NEAR(ResolveParams({"pid", {}, {}}, s).Get("kp_1"), 1.2 * pid.Get("kp_1"), 1e-6 * pid.Get("kp_1"));
  // Given values win over derived defaults.
  EXPECT_EQ(ResolveParams({"pid", {{"kp_1", 5.0}}, {}}, s).Get("kp_1"), 5.0);
}

// Every vessel and reference kind: default runs stay bounded, track, and saturate little.
TEST(DefaultGains, DefaultRunsOnEveryVesselAndReferenceAreSensible) {
  for (const std::string& scenario : ScenarioNames()) {
    const Scenario s = FindScenario(scenario);
    for (const char* name : kControllers) {
      auto ctl = MakeController({name, {}, {}}, s);
      SimOptions options;
      options.record = false;
      const SimResult r = Simulate(s, *ctl, options);
      const Metrics& m = r.metrics;
      std::printf("%-18s %-13s ITAE %10.4g  effort %10.4g  TV %10.4g  sat %.3f %.3f %.3f  max|e| %.3g\n",
                  scenario.c_str(), name, Sum(m.itae), Sum(m.control_energy), Sum(m.total_variation),
                  m.saturated_fraction[0], m.saturated_fraction[1], m.saturated_fraction[2],
                  Max(m.max_error_after_settle));
      EXPECT_FALSE(m.diverged) << scenario << " " << name;
      EXPECT_LE(Max(m.saturated_fraction), kMaxSaturatedFraction) << scenario << " " << name;
      // After settling, within a tenth of the vessel's length (and 0.3 rad) of the reference.
      EXPECT_LT(std::max(m.max_error_after_settle[0], m.max_error_after_settle[1]), 0.1 * s.vessel.length + 0.05)
          << scenario << " " << name;
      EXPECT_LT(m.max_error_after_settle[2], 0.3) << scenario << " " << name;
    }
  }
}

}  // namespace
}  // namespace vt
