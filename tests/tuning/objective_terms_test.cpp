#include <gtest/gtest.h>

#include "engine/config_error.h"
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
  EXPECT_EQ(Aggregate(spec, s), 7.0);
  spec.scenario_weights = {1.0, 0.5, 2.0};
  EXPECT_EQ(Aggregate(spec, s), 1.0 + 1.0 + 8.0);
  spec.aggregate = Aggregate::kMax;
  EXPECT_EQ(Aggregate(spec, s), 8.0);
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
