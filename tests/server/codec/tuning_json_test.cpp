// The spec's JSON form: the issue's shape parses, prints back the same, and
// every bad field is named.
#include "server/codec/tuning_json.h"

#include <gtest/gtest.h>

#include "engine/config_error.h"

namespace vt {
namespace {

json IssueSpec() {
  return json::parse(R"({
    "controller": "tlc", "scenarios": ["paper-case1", {"base": "paper-case2", "T": 50}],
    "parameters": [{"name": "omega_11", "min": 0.05, "max": 2, "scale": "log"},
                   {"name": "omega_21", "min": 0.1, "max": 10, "scale": "log"},
                   {"name": "xi_11", "min": 0.5, "max": 2, "scale": "linear"}],
    "fixed": {"nn": 1, "k_pd": 5},
    "objective": {"metric": "itae", "weights": [1, 1, 2], "aggregate": "max", "effort_weight": 0.001,
                  "saturation_weight": 10},
    "constraints": ["kinetic_bandwidth_ratio>=3"],
    "algorithm": "GN_CRS2_LM", "local_refine": false, "max_evals": 321, "max_seconds": 60, "seed": 9,
    "threads": 2, "keep_runs": "all"})");
}

TEST(TuningJson, ParsesTheIssueShape) {
  const TuningSpec s = TuningSpecFromJson(IssueSpec());
  EXPECT_EQ(s.controller, "tlc");
  ASSERT_EQ(s.scenarios.size(), 2u);
  EXPECT_EQ(s.scenarios[1].T, 50.0);
  ASSERT_EQ(s.parameters.size(), 3u);
  EXPECT_EQ(*s.parameters[0].scale, ParamScale::kLog);
  EXPECT_EQ(*s.parameters[2].min, 0.5);
  EXPECT_EQ(s.fixed.at("k_pd"), 5.0);
  EXPECT_EQ(s.objective.weights[2], 2.0);
  EXPECT_EQ(s.objective.aggregate, Aggregate::kMax);
  EXPECT_EQ(s.objective.effort_weight, 0.001);
  EXPECT_EQ(s.algorithm, Algorithm::kCrs2Lm);
  EXPECT_FALSE(s.local_refine);
  EXPECT_EQ(s.max_evals, 321);
  EXPECT_EQ(s.seed, 9u);
  EXPECT_EQ(s.threads, 2);
  EXPECT_EQ(s.keep_runs, KeepRuns::kAll);
}

TEST(TuningJson, PrintsBackWhatItParsed) {
  const json printed = TuningSpecToJson(TuningSpecFromJson(IssueSpec()));
  EXPECT_EQ(printed["scenarios"][0], "paper-case1");  // unchanged built-in: by name
  EXPECT_TRUE(printed["scenarios"][1].is_object());
  EXPECT_EQ(TuningSpecToJson(TuningSpecFromJson(printed)), printed);
}

std::string FieldOf(const std::string& key, const json& value) {
  json j = IssueSpec();
  if (value.is_null())
    j.erase(key);
  else
    j[key] = value;
  try {
    ResolvedTuningFromJson(j);
  } catch (const ConfigError& e) {
    return e.field();
  }
  return "(accepted)";
}

TEST(TuningJson, ErrorsNameTheField) {
  EXPECT_EQ(FieldOf("controller", nullptr), "controller");
  EXPECT_EQ(FieldOf("controller", 3), "controller");
  EXPECT_EQ(FieldOf("scenarios", "paper-case1"), "scenarios");
  EXPECT_EQ(FieldOf("scenarios", json::array({"paper-case1", "nowhere"})), "scenarios[1]");
  EXPECT_EQ(FieldOf("scenarios", json::parse(R"(["paper-case1", {"h": -1}])")), "scenarios[1].h");
  EXPECT_EQ(
      FieldOf("parameters", json::parse(R"([{"name":"omega_11"},{"name":"omega_21"},{"name":"xi_11","min":"a"}])")),
      "parameters[2].min");
  EXPECT_EQ(FieldOf("parameters", json::parse(R"([{"name":"omega_11","scale":"cubic"}])")), "parameters[0].scale");
  EXPECT_EQ(FieldOf("parameters", json::parse(R"([{"min":1}])")), "parameters[0].name");
  EXPECT_EQ(FieldOf("parameters", json::parse(R"([{"name":"omega_11","step":1}])")), "parameters[0].step");
  EXPECT_EQ(FieldOf("fixed", json::parse(R"({"nope": 1})")), "fixed.nope");
  EXPECT_EQ(FieldOf("objective", json::parse(R"({"weights": [1, 1]})")), "objective.weights");
  EXPECT_EQ(FieldOf("objective", json::parse(R"({"weights": [1, 1, "x"]})")), "objective.weights[2]");
  EXPECT_EQ(FieldOf("objective", json::parse(R"({"aggregate": "mean"})")), "objective.aggregate");
  EXPECT_EQ(FieldOf("objective", json::parse(R"({"metric": "fun"})")), "objective.metric");
  EXPECT_EQ(FieldOf("constraints", json::array({"kinetic_bandwidth_ratio>=3", 4})), "constraints[1]");
  EXPECT_EQ(FieldOf("constraints", json::array({"omega_21/omega_11 >= 300"})), "constraints");
  EXPECT_EQ(FieldOf("algorithm", "GD_MAGIC"), "algorithm");
  EXPECT_EQ(FieldOf("local_refine", 1), "local_refine");
  EXPECT_EQ(FieldOf("max_evals", 2.5), "max_evals");
  EXPECT_EQ(FieldOf("max_evals", 0), "max_evals");
  EXPECT_EQ(FieldOf("seed", -1), "seed");
  EXPECT_EQ(FieldOf("threads", 1000), "threads");
  EXPECT_EQ(FieldOf("keep_runs", "some"), "keep_runs");
  EXPECT_EQ(FieldOf("colour", "red"), "colour");
}

TEST(TuningJson, ParsingLeavesTheMeaningToTheOneResolve) {
  // A spec that is well-formed JSON but names a parameter tlc does not have:
  // the parser takes it, the resolver (run once, by the caller) refuses it.
  json j = IssueSpec();
  j["fixed"] = {{"nope", 1}};
  EXPECT_EQ(TuningSpecFromJson(j).fixed.at("nope"), 1.0);
  EXPECT_THROW(ResolveTuning(TuningSpecFromJson(j)), ConfigError);
  // The resolved form carries the search space with tlc's named rule expanded.
  const ResolvedTuning resolved = ResolvedTuningFromJson(IssueSpec());
  EXPECT_EQ(resolved.spec.controller, "tlc");
  ASSERT_EQ(resolved.problem.space.constraints().size(), 3u);
  EXPECT_EQ(resolved.problem.space.constraints()[0].numerator, "omega_21");
  EXPECT_EQ(resolved.problem.space.constraints()[0].denominator, "omega_11");
  EXPECT_EQ(resolved.problem.max_evals, 321);
}

TEST(TuningJson, EvaluationRoundTripKeepsWhatResumeNeeds) {
  EvaluationRecord e;
  e.index = 17;
  e.stage = "local";
  e.params = {{"omega_11", 0.1 + 0.2}, {"omega_21", 1.0 / 3.0}};
  e.requested = {{"omega_11", 0.2}, {"omega_21", 0.3}};
  e.objective = 123.456789012345678;
  e.search_value = e.objective * (1.0 + 1e-9);
  e.feasible = true;
  ScenarioOutcome s;
  s.scenario = "paper-case1";
  s.cost = 1.5;
  s.metrics.itae = {1.0 / 7.0, 2.0, 3.0};
  e.scenarios = {s};
  const EvaluationRecord back = EvaluationFromJson(json::parse(EvaluationToJson(e).dump()));
  EXPECT_EQ(back.index, 17);
  EXPECT_EQ(back.stage, "local");
  EXPECT_EQ(back.params, e.params);  // bit-exact: replay compares them
  EXPECT_EQ(back.requested, e.requested);
  EXPECT_EQ(back.objective, e.objective);
  EXPECT_EQ(back.search_value, e.search_value);
  ASSERT_EQ(back.scenarios.size(), 1u);
  EXPECT_EQ(back.scenarios[0].metrics.itae[0], 1.0 / 7.0);
}

TEST(TuningJson, ResultHasTheIssueShape) {
  TuningResult r;
  r.best = EvaluationRecord{};
  r.best->objective = 2.5;
  r.best_params = {{"kp_1", 3.0}};
  r.baseline.objective = 10.0;
  r.evaluations = 40;
  r.seconds = 1.25;
  const json j = TuningResultToJson(r, 7);
  EXPECT_EQ(j, json::parse(R"({"best":{"objective":2.5,"params":{"kp_1":3.0}},"baseline":{"objective":10.0},
                               "evaluations":40,"seconds":1.25,"id":7})"));
}

}  // namespace
}  // namespace vt
