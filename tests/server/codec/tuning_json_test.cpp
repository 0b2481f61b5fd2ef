// The spec's JSON form: the documented shape (docs/tuning.md) parses, prints back the same, and
// every bad field is named.
#include "server/codec/tuning_json.h"

#include <gtest/gtest.h>

#include <functional>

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
    "algorithm": "GN_CRS2_LM", "local_refine": false, "local_starts": 2, "max_evals": 321, "max_seconds": 60, "seed": 9,
    "threads": 2, "keep_runs": "all"})");
}

TEST(TuningJson, ParsesTheIssueShape) {
  const TuningSpec s = TuningSpecFromJson(IssueSpec(), ScenarioCatalog());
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
  EXPECT_EQ(s.local_starts, 2);
  EXPECT_EQ(s.max_evals, 321);
  EXPECT_EQ(s.seed, 9u);
  EXPECT_EQ(s.threads, 2);
  EXPECT_EQ(s.keep_runs, KeepRuns::kAll);
}

TEST(TuningJson, PrintsBackWhatItParsed) {
  const json printed = TuningSpecToJson(TuningSpecFromJson(IssueSpec(), ScenarioCatalog()));
  EXPECT_EQ(printed["scenarios"][0], "paper-case1");  // unchanged built-in: by name
  EXPECT_TRUE(printed["scenarios"][1].is_object());
  EXPECT_EQ(TuningSpecToJson(TuningSpecFromJson(printed, ScenarioCatalog())), printed);
}

std::string FieldOf(const std::string& key, const json& value) {
  json j = IssueSpec();
  if (value.is_null())
    j.erase(key);
  else
    j[key] = value;
  try {
    ResolvedTuningFromJson(j, ScenarioCatalog());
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
  EXPECT_EQ(FieldOf("local_starts", 0), "local_starts");
  EXPECT_EQ(FieldOf("local_starts", 9), "local_starts");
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
  EXPECT_EQ(TuningSpecFromJson(j, ScenarioCatalog()).fixed.at("nope"), 1.0);
  EXPECT_THROW(ResolveTuning(TuningSpecFromJson(j, ScenarioCatalog())), ConfigError);
  // The resolved form carries the search space with tlc's named rule expanded.
  const ResolvedTuning resolved = ResolvedTuningFromJson(IssueSpec(), ScenarioCatalog());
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
                               "evaluations":40,"seconds":1.25,"id":7,"ensembles":[],"pareto":[]})"));
}

json RobustSpec() {
  return json::parse(R"({
    "controller": "pid", "algorithm": "pagmo:nsga2", "max_evals": 40,
    "scenarios": ["calm",
                  {"ensemble": {"base": "paper-case2", "samples": 5, "seed": 7, "aggregate": "quantile", "q": 0.75,
                                "vary": {"vessel.m11": {"rel_uniform": 0.2}, "eta0": {"normal": 0.5},
                                         "disturbance.phase": {"uniform": [0, 6.28]}}}},
                  {"base": "paper-case1", "T": 20}],
    "objective": {"tv_weight": 0.01, "scenario_weights": [2, 0.5]},
    "objectives": [{"metric": "itae"}, {"metric": "effort"}, {"metric": "saturation", "weights": [1, 1, 2]}]})");
}

TEST(TuningJson, ParsesEnsemblesObjectivesAndTheObjectiveTerms) {
  const TuningSpec s = TuningSpecFromJson(RobustSpec(), ScenarioCatalog());
  ASSERT_EQ(s.scenarios.size(), 2u);
  ASSERT_EQ(s.ensembles.size(), 1u);
  const ScenarioEnsemble& e = s.ensembles[0];
  EXPECT_EQ(e.base.name, "paper-case2");
  EXPECT_EQ(e.samples, 5);
  EXPECT_EQ(e.seed, 7u);
  EXPECT_EQ(e.aggregate, EnsembleAggregate::kQuantile);
  EXPECT_EQ(e.q, 0.75);
  EXPECT_EQ(e.vary.at("vessel.m11").kind, DistributionKind::kRelUniform);
  EXPECT_EQ(e.vary.at("vessel.m11").a, 0.2);
  EXPECT_EQ(e.vary.at("disturbance.phase").kind, DistributionKind::kUniform);
  EXPECT_EQ(e.vary.at("disturbance.phase").b, 6.28);
  EXPECT_EQ(e.vary.at("eta0").kind, DistributionKind::kNormal);
  EXPECT_EQ(s.objective.tv_weight, 0.01);
  EXPECT_EQ(s.objective.scenario_weights, (std::vector<double>{2, 0.5}));
  ASSERT_EQ(s.objectives.size(), 3u);
  EXPECT_EQ(s.objectives[2].metric, "saturation");
  EXPECT_EQ(s.objectives[2].weights[2], 2.0);
  EXPECT_EQ(s.algorithm, Algorithm::kPagmoNsga2);
  EXPECT_NO_THROW(ResolvedTuningFromJson(RobustSpec(), ScenarioCatalog()));
}

TEST(TuningJson, PrintsEnsemblesBackAfterThePlainScenarios) {
  const json printed = TuningSpecToJson(TuningSpecFromJson(RobustSpec(), ScenarioCatalog()));
  ASSERT_EQ(printed["scenarios"].size(), 3u);
  const json& e = printed["scenarios"][2]["ensemble"];
  EXPECT_EQ(e["base"], "paper-case2");
  EXPECT_EQ(e["held_out_seed"], 8);  // the effective one: seed + 1
  EXPECT_EQ(e["vary"]["disturbance.phase"], json::parse(R"({"uniform": [0, 6.28]})"));
  EXPECT_EQ(printed["objective"]["tv_weight"], 0.01);
  EXPECT_EQ(printed["objectives"][1], json::parse(R"({"metric": "effort", "weights": [1, 1, 1]})"));
  EXPECT_EQ(TuningSpecToJson(TuningSpecFromJson(printed, ScenarioCatalog())), printed);
  // The same samples after the round trip, as a resumed job needs.
  const TuningSpec a = TuningSpecFromJson(RobustSpec(), ScenarioCatalog()), b = TuningSpecFromJson(printed, ScenarioCatalog());
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(ScenarioToJson(DrawSample(a.ensembles[0], i)), ScenarioToJson(DrawSample(b.ensembles[0], i)));
  }
}

std::string RobustFieldOf(const std::function<void(json&)>& change) {
  json j = RobustSpec();
  change(j);
  try {
    ResolvedTuningFromJson(j, ScenarioCatalog());
  } catch (const ConfigError& e) {
    return e.field();
  }
  return "(accepted)";
}

TEST(TuningJson, EnsembleErrorsNameTheirJsonPath) {
  auto vary = [](const char* key, json d) { return [=](json& j) { j["scenarios"][1]["ensemble"]["vary"][key] = d; }; };
  EXPECT_EQ(RobustFieldOf(vary("vessel.m11", {{"rel_uniform", 1.5}})), "scenarios[1].ensemble.vary.vessel.m11.rel_uniform");
  EXPECT_EQ(RobustFieldOf(vary("vessel.m11", {{"rel_uniform", 0.1}, {"normal", 1}})), "scenarios[1].ensemble.vary.vessel.m11");
  EXPECT_EQ(RobustFieldOf(vary("theta", {{"uniform", {2, 1}}})), "scenarios[1].ensemble.vary.theta.uniform[1]");
  EXPECT_EQ(RobustFieldOf(vary("mass", {{"normal", 1}})), "scenarios[1].ensemble.vary.mass");
  EXPECT_EQ(RobustFieldOf([](json& j) { j["scenarios"][1]["ensemble"]["aggregate"] = "median"; }),
            "scenarios[1].ensemble.aggregate");
  EXPECT_EQ(RobustFieldOf([](json& j) { j["scenarios"][1]["ensemble"]["seed"] = -1; }), "scenarios[1].ensemble.seed");
  EXPECT_EQ(RobustFieldOf([](json& j) { j["scenarios"][1]["ensemble"]["held_out_seed"] = 7; }),
            "scenarios[1].ensemble.held_out_seed");
  EXPECT_EQ(RobustFieldOf([](json& j) { j["scenarios"][1]["ensemble"]["alpha"] = 0; }), "scenarios[1].ensemble.alpha");
  EXPECT_EQ(RobustFieldOf([](json& j) { j["scenarios"][1]["ensemble"]["base"] = "nowhere"; }),
            "scenarios[1].ensemble.base");
  EXPECT_EQ(RobustFieldOf([](json& j) { j["scenarios"][1]["extra"] = 1; }), "scenarios[1]");
  // A plain scenario after the ensemble is named by its own position, not its index among the plain ones.
  EXPECT_EQ(RobustFieldOf([](json& j) { j["scenarios"][2]["h"] = -1; }), "scenarios[2].h");
  EXPECT_EQ(RobustFieldOf([](json& j) { j["objectives"][1]["metric"] = "speed"; }), "objectives[1].metric");
  EXPECT_EQ(RobustFieldOf([](json& j) { j["objectives"][1]["weight"] = 1; }), "objectives[1].weight");
  EXPECT_EQ(RobustFieldOf([](json& j) { j["objective"]["scenario_weights"] = {1}; }), "objective.scenario_weights");
  EXPECT_EQ(RobustFieldOf([](json& j) { j["objective"]["tv_weight"] = -1; }), "objective.tv_weight");
  EXPECT_EQ(RobustFieldOf([](json& j) { j["algorithm"] = "pagmo:cmaes"; }), "objectives");
}

TEST(TuningJson, ResultCarriesEnsemblesAndTheParetoFront) {
  TuningResult r;
  EnsembleReport e;
  e.base = "paper-case2";
  e.samples = 64;
  e.seed = 7;
  e.held_out_seed = 8;
  e.metric = "itae";
  e.best.axes[1] = {1, 2, 3, 4};
  e.best.cost = {5, 6, 7, 8};
  e.best.worst_index = 12;
  e.best.aggregate = 7.5;
  r.ensembles = {e};
  r.pareto = {{3, {{"kp_1", 2.0}}, {1.5, 20.0}}};
  const json j = TuningResultToJson(r, nullptr);
  const json& x = j["ensembles"][0];
  EXPECT_EQ(x["index"], 0);
  EXPECT_EQ(x["held_out"], nullptr);
  EXPECT_EQ(x["best"]["axes"][1], json::parse(R"({"axis":"y","min":1.0,"median":2.0,"p90":3.0,"max":4.0})"));
  EXPECT_EQ(x["best"]["cost"], json::parse(R"({"min":5.0,"median":6.0,"p90":7.0,"max":8.0})"));
  EXPECT_EQ(x["best"]["worst_index"], 12);
  EXPECT_EQ(x["best"]["aggregate"], 7.5);
  EXPECT_EQ(x["best"]["diverged"], false);
  EXPECT_EQ(j["pareto"], json::parse(R"([{"index":3,"params":{"kp_1":2.0},"objectives":[1.5,20.0]}])"));
  r.ensembles[0].has_held_out = true;
  EXPECT_TRUE(TuningResultToJson(r, nullptr)["ensembles"][0]["held_out"].contains("baseline"));
}

}  // namespace
}  // namespace vt
