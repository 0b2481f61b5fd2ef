#pragma once
/// What a tuning job is asked to do (docs/tuning.md): the controller, the scenarios,
/// the searched parameters with their ranges, fixed values, the objective,
/// constraints, the NLopt algorithm and the budget. Plain data: the JSON form
/// lives in server/tuning_json.h, validation in ValidateTuningSpec.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/scenario.h"
#include "ensemble.h"

namespace vt {

enum class Algorithm {
  kDirectL,
  kCrs2Lm,
  kIsres,
  kEsch,
  kBobyqa,
  kNelderMead,
  kSbplx,
  kCobyla,
  kAuto,
  kPagmoCmaes,
  kPagmoXnes,
  kPagmoSade,
  kPagmoPso,
  kPagmoNsga2,
  kPagmoMoead,
};

/// "GN_DIRECT_L", ..., "auto": the names of the spec, in the documented order (docs/tuning.md).
const std::vector<std::pair<Algorithm, std::string>>& AlgorithmNames();
const std::string& AlgorithmName(Algorithm a);
/// ConfigError(field) listing the known names.
Algorithm ParseAlgorithm(const std::string& name, const std::string& field);
bool IsGlobal(Algorithm a);
/// Uses NLopt's random numbers (nlopt::srand(seed) before each run).
bool IsStochastic(Algorithm a);
/// Takes NLopt inequality constraints natively (the others get a penalty).
bool SupportsInequalityConstraints(Algorithm a);
/// A pagmo2 population algorithm (evaluated a generation at a time, in parallel).
bool IsPagmo(Algorithm a);
/// pagmo:nsga2 and pagmo:moead: they take the spec's `objectives` and give a Pareto front.
bool IsMultiObjective(Algorithm a);

enum class ParamScale { kLinear, kLog };
enum class Aggregate { kSum, kMax };
enum class KeepRuns { kNone, kBest, kAll };

/// One searched parameter; unset fields come from the controller's schema.
struct ParameterRange {
  std::string name;
  std::optional<double> min{};
  std::optional<double> max{};
  std::optional<ParamScale> scale{};
};

/// The per-scenario cost: sum_i w_i metric_i + effort_weight sum_i int|tau_i| dt
/// + saturation_weight sum_i saturated_fraction_i + tv_weight sum_i TV(tau_i)
/// (total variation sum_k |tau_i,k - tau_i,k-1|, which chattering inflates);
/// scenario s's cost times scenario_weights[s], combined by sum or max.
struct ObjectiveSpec {
  std::string metric{"itae"};  ///< itae, itae_vs_filtered, iae, ise, max_error_after_settle
  std::array<double, 3> weights{1.0, 1.0, 1.0};
  Aggregate aggregate{Aggregate::kSum};
  double effort_weight{0.0};
  double saturation_weight{0.0};
  double tv_weight{0.0};
  std::vector<double> scenario_weights;  ///< one per scenario; empty = all 1
};

/// One objective of a multi-objective job: a tracking metric (weighted sum
/// over the axes), "effort" (sum_i int |tau_i| dt) or "saturation" (sum_i
/// saturated_fraction_i); scenarios combined as objective.aggregate says.
struct ObjectiveTerm {
  std::string metric;
  std::array<double, 3> weights{1.0, 1.0, 1.0};
};

struct TuningSpec {
  std::string controller;
  std::vector<Scenario> scenarios;
  std::vector<ScenarioEnsemble> ensembles;  ///< each counts as one scenario: its samples' aggregate
  std::vector<ParameterRange> parameters;  ///< empty: every tunable parameter of the schema
  std::map<std::string, double> fixed;     ///< held at these values, never searched
  ObjectiveSpec objective;
  std::vector<ObjectiveTerm> objectives;  ///< multi-objective algorithms only: 2 to 8 terms
  std::vector<std::string> constraints;  ///< "kinetic_bandwidth_ratio>=3", "omega_21/omega_11>=3"
  Algorithm algorithm{Algorithm::kAuto};
  bool local_refine{true};  ///< after a global algorithm, refine locally from its best point
  /// The refinement's local optimisers, started from as many distinct best
  /// points and run in lockstep (their points simulated together).
  int local_starts{1};
  long max_evals{200};
  double max_seconds{0.0};  ///< 0: no time limit (a time limit makes the result depend on speed)
  unsigned seed{1};
  int threads{1};
  KeepRuns keep_runs{KeepRuns::kBest};
};

inline constexpr long kMaxTuningEvals = 1'000'000;
inline constexpr int kMaxTuningThreads = 64;
inline constexpr int kMaxLocalStarts = 8;
/// Plain scenarios plus every ensemble's samples.
inline constexpr long kMaxTuningSimulations = 4096;

const std::vector<std::string>& ObjectiveMetricNames();
/// ObjectiveMetricNames plus "effort" and "saturation".
const std::vector<std::string>& ObjectiveTermNames();

/// Checks everything that does not need the search space (names the field:
/// "scenarios[1].h", "objective.weights[2]", "max_evals", ...). The parameters,
/// fixed values and constraints are checked by BuildSearchSpace.
void ValidateTuningSpec(const TuningSpec& spec);

}  // namespace vt
