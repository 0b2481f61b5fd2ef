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
      {Algorithm::kAuto, "auto"},           {Algorithm::kPagmoCmaes, "pagmo:cmaes"},
      {Algorithm::kPagmoXnes, "pagmo:xnes"}, {Algorithm::kPagmoSade, "pagmo:sade"},
      {Algorithm::kPagmoPso, "pagmo:pso"},   {Algorithm::kPagmoNsga2, "pagmo:nsga2"},
      {Algorithm::kPagmoMoead, "pagmo:moead"},
  };
  return names;
}

const std::string& AlgorithmName(Algorithm a) {
  for (const auto& [alg, name] : AlgorithmNames()) {
    if (alg == a) return name;
  }
  static const std::string unknown = "?";
  return unknown;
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

bool IsPagmo(Algorithm a) {
  return a == Algorithm::kPagmoCmaes || a == Algorithm::kPagmoXnes || a == Algorithm::kPagmoSade ||
         a == Algorithm::kPagmoPso || IsMultiObjective(a);
}

bool IsMultiObjective(Algorithm a) { return a == Algorithm::kPagmoNsga2 || a == Algorithm::kPagmoMoead; }

const std::vector<std::string>& ObjectiveMetricNames() {
  static const std::vector<std::string> names = {"itae", "itae_vs_filtered", "iae", "ise", "max_error_after_settle"};
  return names;
}

const std::vector<std::string>& ObjectiveTermNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = ObjectiveMetricNames();
    n.push_back("effort");
    n.push_back("saturation");
    return n;
  }();
  return names;
}

namespace {

std::string Joined(const std::vector<std::string>& names) {
  std::string known;
  for (const std::string& m : names) known += (known.empty() ? "" : ", ") + m;
  return known;
}

void RequireWeights(const std::string& field, const std::array<double, 3>& weights) {
  double sum = 0.0;
  for (size_t i = 0; i < 3; ++i) {
    RequireFiniteInRange(field + "[" + std::to_string(i) + "]", weights[i], 0.0, 1e9);
    sum += weights[i];
  }
  if (sum <= 0.0) throw ConfigError(field, "at least one weight must be > 0");
}

void ValidateObjectives(const TuningSpec& spec) {
  const bool multi = IsMultiObjective(spec.algorithm);
  if (!multi && !spec.objectives.empty()) {
    throw ConfigError("objectives", "needs a multi-objective algorithm (pagmo:nsga2, pagmo:moead); '" +
                                        AlgorithmName(spec.algorithm) + "' minimises `objective`");
  }
  if (!multi) return;
  if (spec.objectives.size() < 2 || spec.objectives.size() > 8) {
    throw ConfigError("objectives", AlgorithmName(spec.algorithm) + " needs 2 to 8 objectives, got " +
                                        std::to_string(spec.objectives.size()));
  }
  const auto& names = ObjectiveTermNames();
  for (size_t i = 0; i < spec.objectives.size(); ++i) {
    const std::string field = "objectives[" + std::to_string(i) + "]";
    const ObjectiveTerm& t = spec.objectives[i];
    if (std::find(names.begin(), names.end(), t.metric) == names.end()) {
      throw ConfigError(field + ".metric", "unknown metric '" + t.metric + "' (known: " + Joined(names) + ")");
    }
    RequireWeights(field + ".weights", t.weights);
  }
}

}  // namespace

void ValidateTuningSpec(const TuningSpec& spec) {
  FindController(spec.controller);
  if (spec.scenarios.empty() && spec.ensembles.empty()) throw ConfigError("scenarios", "needs at least one scenario");
  if (spec.scenarios.size() > 64) throw ConfigError("scenarios", "at most 64 scenarios");
  long simulations = static_cast<long>(spec.scenarios.size());
  for (size_t k = 0; k < spec.ensembles.size(); ++k) {
    try {
      ValidateEnsemble(spec.ensembles[k]);
    } catch (const ConfigError& e) {
      throw ConfigError("ensembles[" + std::to_string(k) + "]." + e.field(), e.message());
    }
    simulations += spec.ensembles[k].samples;
  }
  if (simulations > kMaxTuningSimulations) {
    throw ConfigError("scenarios", "at most " + std::to_string(kMaxTuningSimulations) +
                                       " simulations per candidate (plain scenarios plus ensemble samples), got " +
                                       std::to_string(simulations));
  }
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
    throw ConfigError("objective.metric", "unknown metric '" + o.metric + "' (known: " + Joined(metrics) + ")");
  }
  RequireWeights("objective.weights", o.weights);
  ValidateObjectives(spec);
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
  if (spec.local_starts < 1 || spec.local_starts > kMaxLocalStarts) {
    throw ConfigError("local_starts", "must be an integer in [1, " + std::to_string(kMaxLocalStarts) + "], got " +
                                          std::to_string(spec.local_starts));
  }
}

}  // namespace vt
