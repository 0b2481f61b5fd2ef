#include "tuning_spec.h"

#include <algorithm>

#include "engine/config_error.h"
#include "engine/controller_registry.h"

namespace vt {

const std::vector<std::pair<Algorithm, std::string>>& AlgorithmNames() {
  static const std::vector<std::pair<Algorithm, std::string>> names = {
      {Algorithm::kDirectL, "GN_DIRECT_L"}, {Algorithm::kCrs2Lm, "GN_CRS2_LM"},
      {Algorithm::kIsres, "GN_ISRES"},      {Algorithm::kEsch, "GN_ESCH"},
      {Algorithm::kBobyqa, "LN_BOBYQA"},    {Algorithm::kNelderMead, "LN_NELDERMEAD"},
      {Algorithm::kSbplx, "LN_SBPLX"},      {Algorithm::kCobyla, "LN_COBYLA"},
      {Algorithm::kAuto, "auto"},
  };
  return names;
}

const std::string& AlgorithmName(Algorithm a) {
  for (const auto& [alg, name] : AlgorithmNames()) {
    if (alg == a) return name;
  }
  return AlgorithmNames().back().second;
}

Algorithm ParseAlgorithm(const std::string& name, const std::string& field) {
  std::string known;
  for (const auto& [alg, n] : AlgorithmNames()) {
    if (n == name) return alg;
    known += (known.empty() ? "" : ", ") + n;
  }
  throw ConfigError(field, "unknown algorithm '" + name + "' (known: " + known + ")");
}

bool IsGlobal(Algorithm a) {
  return a == Algorithm::kDirectL || a == Algorithm::kCrs2Lm || a == Algorithm::kIsres || a == Algorithm::kEsch;
}

bool IsStochastic(Algorithm a) { return a == Algorithm::kCrs2Lm || a == Algorithm::kIsres || a == Algorithm::kEsch; }

bool SupportsInequalityConstraints(Algorithm a) { return a == Algorithm::kIsres || a == Algorithm::kCobyla; }

const std::vector<std::string>& ObjectiveMetricNames() {
  static const std::vector<std::string> names = {"itae", "itae_vs_filtered", "iae", "ise", "max_error_after_settle"};
  return names;
}

void ValidateTuningSpec(const TuningSpec& spec) {
  FindController(spec.controller);
  if (spec.scenarios.empty()) throw ConfigError("scenarios", "needs at least one scenario");
  if (spec.scenarios.size() > 64) throw ConfigError("scenarios", "at most 64 scenarios");
  for (size_t i = 0; i < spec.scenarios.size(); ++i) {
    try {
      ValidateScenario(spec.scenarios[i]);
    } catch (const ConfigError& e) {
      throw ConfigError("scenarios[" + std::to_string(i) + "]." + e.field(), e.message());
    }
  }
  const ObjectiveSpec& o = spec.objective;
  const auto& metrics = ObjectiveMetricNames();
  if (std::find(metrics.begin(), metrics.end(), o.metric) == metrics.end()) {
    std::string known;
    for (const std::string& m : metrics) known += (known.empty() ? "" : ", ") + m;
    throw ConfigError("objective.metric", "unknown metric '" + o.metric + "' (known: " + known + ")");
  }
  double weight_sum = 0.0;
  for (size_t i = 0; i < 3; ++i) {
    RequireFiniteInRange("objective.weights[" + std::to_string(i) + "]", o.weights[i], 0.0, 1e9);
    weight_sum += o.weights[i];
  }
  if (weight_sum <= 0.0) throw ConfigError("objective.weights", "at least one weight must be > 0");
  RequireFiniteInRange("objective.effort_weight", o.effort_weight, 0.0, 1e9);
  RequireFiniteInRange("objective.saturation_weight", o.saturation_weight, 0.0, 1e12);
  RequireFiniteInRange("objective.tv_weight", o.tv_weight, 0.0, 1e9);
  if (!o.scenario_weights.empty() && o.scenario_weights.size() != spec.scenarios.size()) {
    throw ConfigError("objective.scenario_weights", "needs one weight per scenario (" +
                                                        std::to_string(spec.scenarios.size()) + "), got " +
                                                        std::to_string(o.scenario_weights.size()));
  }
  for (size_t i = 0; i < o.scenario_weights.size(); ++i) {
    RequireFiniteInRange("objective.scenario_weights[" + std::to_string(i) + "]", o.scenario_weights[i], 0.0, 1e9);
  }
  if (spec.max_evals < 1 || spec.max_evals > kMaxTuningEvals) {
    throw ConfigError("max_evals", "must be an integer in [1, " + std::to_string(kMaxTuningEvals) + "], got " +
                                       std::to_string(spec.max_evals));
  }
  RequireFiniteInRange("max_seconds", spec.max_seconds, 0.0, 30.0 * 86400.0);
  if (spec.threads < 1 || spec.threads > kMaxTuningThreads) {
    throw ConfigError("threads", "must be an integer in [1, " + std::to_string(kMaxTuningThreads) + "], got " +
                                     std::to_string(spec.threads));
  }
}

}  // namespace vt
