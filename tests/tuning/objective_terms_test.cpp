#include <gtest/gtest.h>

#include "engine/config_error.h"
#include "engine/controller_registry.h"
#include "engine/scenario.h"
#include "tuning/objective.h"

namespace vt {
namespace {

Metrics Sample() {
  Metrics m;
  m.itae = {1.0, 2.0, 3.0};
  m.total_variation = {10.0, 20.0, 30.0};
  m.control_energy = {5.0, 5.0, 5.0};
  return m;
}

TEST(ObjectiveTerms, TvWeightChargesTotalVariation) {
  ObjectiveSpec spec;
  EXPECT_EQ(ScenarioCost(spec, Sample(), 10.0), 6.0);
  spec.tv_weight = 0.5;
  EXPECT_EQ(ScenarioCost(spec, Sample(), 10.0), 6.0 + 0.5 * 60.0);
}

TEST(ObjectiveTerms, ScenarioWeightsScaleEachScenariosCost) {
  std::vector<ScenarioOutcome> s(3);
  s[0].cost = 1.0;
  s[1].cost = 2.0;
  s[2].cost = 4.0;
  ObjectiveSpec spec;
  EXPECT_EQ(Aggregate(spec, SingleGroups(s.size()), s), 7.0);
  spec.scenario_weights = {1.0, 0.5, 2.0};
  EXPECT_EQ(Aggregate(spec, SingleGroups(s.size()), s), 1.0 + 1.0 + 8.0);
  spec.aggregate = Aggregate::kMax;
  EXPECT_EQ(Aggregate(spec, SingleGroups(s.size()), s), 8.0);
}

TEST(ObjectiveTerms, WeightsAreValidatedWithTheirPath) {
  TuningSpec spec;
  spec.controller = "pid";
  spec.scenarios = {FindScenario("calm"), FindScenario("paper-case1")};
  spec.objective.scenario_weights = {1.0};
  try {
    ValidateTuningSpec(spec);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "objective.scenario_weights");
  }
  spec.objective.scenario_weights = {1.0, -1.0};
  try {
    ValidateTuningSpec(spec);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "objective.scenario_weights[1]");
  }
  spec.objective.scenario_weights = {};
  spec.objective.tv_weight = -1.0;
  try {
    ValidateTuningSpec(spec);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "objective.tv_weight");
  }
}

// The chattering term changes the optimum's ranking: a chattering candidate loses once TV is charged.
TEST(ObjectiveTerms, ChatteringCandidateLosesWhenTvIsCharged) {
  Metrics smooth = Sample(), chattering = Sample();
  chattering.itae = {0.5, 1.0, 1.5};
  chattering.total_variation = {1e5, 1e5, 1e5};
  ObjectiveSpec spec;
  EXPECT_LT(ScenarioCost(spec, chattering, 10.0), ScenarioCost(spec, smooth, 10.0));
  spec.tv_weight = 1e-3;
  EXPECT_GT(ScenarioCost(spec, chattering, 10.0), ScenarioCost(spec, smooth, 10.0));
}

}  // namespace
}  // namespace vt

#include "tuning/tuner.h"

namespace vt {
namespace {

// Robust tuning over three Gauss-Markov seeds of a user-defined vessel on a
// waypoint path with a 20 % mass error in the controller's model: the search
// starts from the defaults derived for that vessel and improves on them.
TEST(ObjectiveTerms, RobustTuningOverThreeSeedsOfAUserScenario) {
  Scenario base = FindScenario("cybership2-survey");
  base.name = "my-boat";
  base.vessel.name = "my-boat";
  base.vessel.m11 = 40.0;
  base.vessel.m22 = 55.0;
  base.vessel.m33 = 4.5;
  base.vessel.m23 = base.vessel.m32 = 0.8;
  base.vessel.d22q = 5.0;
  base.vessel.length = 1.6;
  base.reference.kind = ReferenceSpec::Kind::kWaypoints;
  base.reference.waypoints = {{5.0, 0.0}, {5.0, 3.0}, {0.0, 3.0}};
  base.T = 40.0;
  VesselParams model = base.vessel;
  model.m11 *= 1.2;
  model.m22 *= 1.2;
  model.m33 *= 1.2;
  base.controller_vessel = model;
  base.disturbance.gauss_markov.sigma = Vec3(1.0, 1.0, 0.2);
  base.disturbance.gauss_markov.time_constant = Vec3::Constant(10.0);
  TuningSpec spec;
  spec.controller = "pid";
  for (std::uint64_t seed : {1, 2, 3}) {
    Scenario s = base;
    s.disturbance.gauss_markov.seed = seed;
    spec.scenarios.push_back(s);
  }
  spec.parameters = {{"kp_1", 1.0, 2000.0, ParamScale::kLog}, {"kd_1", 1.0, 2000.0, ParamScale::kLog}};
  spec.objective.tv_weight = 1e-3;
  spec.max_evals = 20;
  spec.keep_runs = KeepRuns::kNone;
  const TuningResult r = RunTuning(spec);
  ASSERT_TRUE(r.best.has_value());
  EXPECT_LE(r.best->objective, r.baseline.objective);
  EXPECT_FALSE(r.best->diverged);
  // The baseline is the derived default for this vessel's (model) surge mass, not CyberShip II's:
  // kp = m (2 xi w1 w2 + w2^2) with both bandwidths divided by the Froude time scale
  // sqrt(L / 1.255 m), so kp scales by (m11 / 25.8) / (L / 1.255).
  const ParamValues defaults = ResolveParams({"pid", {}, {}}, spec.scenarios[0]);
  const double study_kp = ParamValues::Resolve(FindController("pid").schema, {}).Get("kp_1");
  EXPECT_NEAR(defaults.Get("kp_1") / study_kp, (model.m11 / 25.8) / (base.vessel.length / 1.255), 1e-9);
}

}  // namespace
}  // namespace vt
