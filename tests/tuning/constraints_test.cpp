// Bounds and constraints are never violated by any simulated point, whether
// the algorithm takes NLopt constraints (ISRES, COBYLA) or a penalty; and a
// diverging candidate gets the finite penalty.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/config_error.h"
#include "engine/controller_registry.h"
#include "test_objectives.h"

namespace vt {
namespace {

// The bowl's minimum (a = 2, c = 7) violates a / c >= 1: the constraint is active.
std::vector<RatioConstraint> AOverCAtLeastOne() { return {{"a", "c", 1.0, true, "a/c>=1"}}; }

class NeverViolates : public ::testing::TestWithParam<Algorithm> {};

TEST_P(NeverViolates, BoundsOrConstraints) {
  testing::BowlObjective objective;
  const TuningProblem problem = testing::BowlProblem(GetParam(), 400, AOverCAtLeastOne());
  const TuningResult r = Tune(problem, objective);
  ASSERT_FALSE(objective.points.empty());
  for (const ParamMap& p : objective.points) {
    for (const SearchDimension& d : problem.space.dimensions()) {
      EXPECT_GE(p.at(d.name), d.min);
      EXPECT_LE(p.at(d.name), d.max);
    }
    if (&p == &objective.points.front()) continue;  // the baseline: the defaults as given
    EXPECT_GE(p.at("a") / p.at("c"), 1.0 - 1e-8) << "a=" << p.at("a") << " c=" << p.at("c");
  }
  ASSERT_TRUE(r.best);
  // The constrained optimum lies on a = c; every algorithm gets near it.
  EXPECT_NEAR(r.best->params.at("a") / r.best->params.at("c"), 1.0, 0.25) << AlgorithmName(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Algorithms, NeverViolates,
                         ::testing::Values(Algorithm::kDirectL, Algorithm::kCrs2Lm, Algorithm::kIsres, Algorithm::kEsch,
                                           Algorithm::kBobyqa, Algorithm::kNelderMead, Algorithm::kSbplx,
                                           Algorithm::kCobyla, Algorithm::kAuto),
                         [](const auto& info) { return AlgorithmName(info.param); });

TEST(SearchSpace, ProjectionClosesTheRatioFromBothSides) {
  const SearchSpace space = testing::BowlSpace(AOverCAtLeastOne());
  ParamMap p{{"a", 1.0}, {"b", 0.0}, {"c", 4.0}};
  ASSERT_TRUE(space.Project(p));
  EXPECT_NEAR(p.at("a"), 2.0, 1e-12);  // geometric mean: sqrt(1 x 4)
  EXPECT_NEAR(p.at("c"), 2.0, 1e-12);
  EXPECT_EQ(p.at("b"), 0.0);
}

TEST(SearchSpace, LogScaleMapsTheUnitBoxGeometrically) {
  const SearchSpace space = testing::BowlSpace();
  const double u[3] = {0.5, 0.5, 0.25};
  const ParamMap p = space.ToParams(u);
  EXPECT_NEAR(p.at("a"), 1.0, 1e-12);  // sqrt(0.01 x 100)
  EXPECT_NEAR(p.at("b"), 0.0, 1e-12);
  EXPECT_NEAR(p.at("c"), 2.5, 1e-12);
  const std::vector<double> back = space.ToUnit(p);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], u[i], 1e-12);
}

TEST(SearchSpace, FixedParametersAreLeftOutOfTheVector) {
  TuningSpec spec;
  spec.controller = "pid";
  spec.fixed = {{"kp_1", 30.0}, {"ki_1", 2.0}};
  const SearchSpace space = BuildSearchSpace(spec, FindController("pid").schema);
  EXPECT_EQ(space.size(), 7u);
  for (const SearchDimension& d : space.dimensions()) EXPECT_TRUE(d.name != "kp_1" && d.name != "ki_1");
  EXPECT_EQ(space.base().at("kp_1"), 30.0);
}

std::string FieldOf(const TuningSpec& spec) {
  try {
    ResolveTuning(spec);
  } catch (const ConfigError& e) {
    return e.field();
  }
  return "(accepted)";
}

TEST(TuningSpec, ErrorsNameTheField) {
  TuningSpec ok;
  ok.controller = "pid";
  ok.scenarios = {FindScenario("paper-case1")};
  EXPECT_EQ(FieldOf(ok), "(accepted)");
  auto with = [&](auto change) {
    TuningSpec s = ok;
    change(s);
    return FieldOf(s);
  };
  EXPECT_EQ(with([](TuningSpec& s) { s.controller = "nope"; }), "controller");
  EXPECT_EQ(with([](TuningSpec& s) { s.scenarios.clear(); }), "scenarios");
  EXPECT_EQ(with([](TuningSpec& s) {
              s.scenarios.push_back(FindScenario("paper-case2"));
              s.scenarios[1].h = -1;
            }),
            "scenarios[1].h");
  EXPECT_EQ(with([](TuningSpec& s) { s.parameters = {{"kp_1"}, {"kd_1"}, {"kp_2", 5.0, 1.0}}; }), "parameters[2].max");
  EXPECT_EQ(with([](TuningSpec& s) { s.parameters = {{"kp_1", -1.0}}; }), "parameters[0].min");
  EXPECT_EQ(with([](TuningSpec& s) { s.parameters = {{"kp_1", 0.0, 10.0, ParamScale::kLog}}; }), "parameters[0].min");
  EXPECT_EQ(with([](TuningSpec& s) { s.parameters = {{"zz"}}; }), "parameters[0].name");
  EXPECT_EQ(with([](TuningSpec& s) { s.parameters = {{"kp_1"}, {"kp_1"}}; }), "parameters[1].name");
  EXPECT_EQ(with([](TuningSpec& s) { s.fixed = {{"zz", 1.0}}; }), "fixed.zz");
  EXPECT_EQ(with([](TuningSpec& s) { s.fixed = {{"kp_1", 1e9}}; }), "fixed.kp_1");
  EXPECT_EQ(with([](TuningSpec& s) { s.objective.metric = "speed"; }), "objective.metric");
  EXPECT_EQ(with([](TuningSpec& s) { s.objective.weights = {0, 0, 0}; }), "objective.weights");
  EXPECT_EQ(with([](TuningSpec& s) { s.objective.weights = {1, -1, 0}; }), "objective.weights[1]");
  EXPECT_EQ(with([](TuningSpec& s) { s.objective.effort_weight = -1; }), "objective.effort_weight");
  EXPECT_EQ(with([](TuningSpec& s) { s.constraints = {"kinetic_bandwidth_ratio>=3"}; }), "constraints[0]");
  EXPECT_EQ(with([](TuningSpec& s) { s.constraints = {"kp_1/kd_1>=x"}; }), "constraints[0]");
  EXPECT_EQ(with([](TuningSpec& s) {
              s.parameters = {{"kp_1", 1.0, 10.0}, {"kd_1", 1.0, 10.0}};
              s.constraints = {"kp_1/kd_1>=1", "kp_1/zz>=1"};
            }),
            "constraints[1]");
  EXPECT_EQ(with([](TuningSpec& s) { s.max_evals = 0; }), "max_evals");
  EXPECT_EQ(with([](TuningSpec& s) { s.max_seconds = -1; }), "max_seconds");
  EXPECT_EQ(with([](TuningSpec& s) { s.threads = 0; }), "threads");
}

TEST(TuningSpec, RatioNeedsPositiveRangesAndAFeasiblePoint) {
  TuningSpec s;
  s.controller = "pid";
  s.scenarios = {FindScenario("paper-case1")};
  s.parameters = {{"kp_1", 1.0, 10.0}, {"kd_1", 1.0, 10.0}};
  s.constraints = {"kp_1/kd_1>=100"};
  EXPECT_EQ(FieldOf(s), "constraints");
  s.parameters = {{"kp_1"}, {"kd_1", 1.0, 10.0}};  // kp_1's schema minimum is 0
  s.constraints = {"kp_1/kd_1>=2"};
  EXPECT_EQ(FieldOf(s), "constraints[0]");
}

// A diverging candidate: open-loop surge force on a vessel whose actuators are
// unlimited; beyond ~7,000 N the surge speed passes the divergence bound.
TuningSpec DivergingSpec() {
  TuningSpec spec;
  spec.controller = "open_loop";
  Scenario s = FindScenario("calm");
  s.tau_max = Vec3::Constant(1e9);
  s.tau_min = Vec3::Constant(-1e9);
  s.T = 120.0;
  s.h = 0.05;
  spec.scenarios = {s};
  spec.parameters = {{"tau_u", 0.0, 1e4}};
  spec.algorithm = Algorithm::kDirectL;
  spec.max_evals = 15;
  spec.keep_runs = KeepRuns::kNone;
  return spec;
}

TEST(Divergence, GetsALargeFinitePenaltyNeverNaN) {
  SimulationObjective objective("open_loop", DivergingSpec().scenarios, ObjectiveSpec{}, 1);
  const std::atomic<bool> no_cancel{false};
  const auto out = objective.Evaluate({{"tau_u", 1e4}, {"tau_v", 0.0}, {"tau_r", 0.0}}, false, no_cancel);
  ASSERT_TRUE(out);
  EXPECT_TRUE(out->diverged);
  EXPECT_TRUE(std::isfinite(out->objective));
  EXPECT_GE(out->objective, kDivergencePenalty);
  EXPECT_LE(out->objective, 2.0 * kDivergencePenalty);

  testing::RecordingSink sink;
  TuneControl control;
  control.sink = &sink;
  const TuningResult r = RunTuning(DivergingSpec(), control);
  bool saw_divergence = false;
  for (const EvaluationRecord& e : sink.evaluations) {
    EXPECT_TRUE(std::isfinite(e.search_value));
    if (e.diverged) {
      saw_divergence = true;
      EXPECT_GE(e.objective, kDivergencePenalty);
    } else {
      EXPECT_LT(e.objective, kDivergencePenalty);
    }
  }
  EXPECT_TRUE(saw_divergence);
  ASSERT_TRUE(r.best);
  EXPECT_FALSE(r.best->diverged);
}

TEST(Divergence, EarlierDivergenceCostsMore) {
  Metrics early, late;
  early.diverged = late.diverged = true;
  early.diverged_at = 10.0;
  late.diverged_at = 90.0;
  EXPECT_GT(ScenarioCost({}, early, 100.0), ScenarioCost({}, late, 100.0));
  Metrics never_ran;
  never_ran.diverged = true;  // diverged_at NaN
  EXPECT_EQ(ScenarioCost({}, never_ran, 100.0), 2.0 * kDivergencePenalty);
}

}  // namespace
}  // namespace vt
