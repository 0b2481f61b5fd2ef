#pragma once
/// The auto-tuner: a thin wrapper over NLopt 2.7.1 (docs/tuning.md).
///
/// Stages. A pagmo algorithm (pagmo_stage.h) runs alone for the whole budget
/// (stage "pagmo"; local_refine applies to NLopt's global algorithms). A local algorithm runs alone from the defaults. A global one
/// (GN_*) with local_refine, and `auto` (GN_DIRECT_L then LN_BOBYQA), spend
/// kGlobalShare of the budget globally, then refine locally from the best point
/// (LN_BOBYQA, or LN_COBYLA when the spec has constraints), or from the
/// defaults when their baseline beat every global evaluation. With
/// local_starts k > 1 the refinement is k local optimisers from the k best
/// distinct points, stepped in lockstep (nlopt_lockstep.h): each round's
/// points are simulated as one batch, in optimiser order.
///
/// Constraints. Every simulated point is within the bounds and meets every
/// constraint: a request that violates one is projected onto the constraint
/// (SearchSpace::Project) and simulated there. GN_ISRES and LN_COBYLA also get
/// the constraints as NLopt inequality constraints; every other algorithm sees
/// objective x (1 + kConstraintPenalty x violation) instead.
///
/// Determinism. NLopt asks for one point at a time; the scenarios of a point
/// run in parallel and are combined in scenario order, and with more than one
/// thread a lookahead (nlopt_lookahead.h) simulates the points NLopt will ask
/// for next together with the one it asks for now. The engine is
/// bit-deterministic and NLopt only ever sees exact values in its own request
/// order, so the sequence of points and values, and so the result, is the
/// same for a seed whatever the thread count. nlopt::srand(seed + stage)
/// is called on the job's thread right before each stochastic stage: Debian's
/// libnlopt keeps its Mersenne-Twister state thread-local (.tbss), so
/// concurrent jobs on other threads do not disturb it. A max_seconds limit is
/// the one input that makes a run depend on speed.
///
/// Cancellation. The objective checks the flag before each evaluation and each
/// scenario; once set, no new simulation starts and NLopt is stopped by
/// throwing nlopt::forced_stop from the objective (the one exception that
/// crosses into NLopt's C++ wrapper, which turns it into force_stop). Any other
/// error is caught in the objective, NLopt is stopped the same way, and the
/// error is rethrown by Tune after optimize returns.
///
/// Resume: replay. The stored evaluations of an interrupted job are handed in
/// (TuneControl::prior); the job reruns with the same seed and, while NLopt
/// asks for exactly the stored points in order, answers from the store without
/// simulating. So the resumed job follows the same path as an uninterrupted
/// one, each evaluation is counted once, and nothing is stored twice. If the
/// requested point ever differs (other code version), replay stops and the job
/// restarts from the best stored point with the local algorithm and the budget
/// that remains (stage "restart"); all stored evaluations still count.
#include <atomic>
#include <optional>
#include <vector>

#include "ensemble_report.h"
#include "evaluation.h"
#include "objective.h"
#include "search_space.h"
#include "task_evaluator.h"
#include "tuning_spec.h"

namespace vt {

inline constexpr double kGlobalShare = 0.7;
inline constexpr double kConstraintPenalty = 10.0;

/// A spec checked and turned into what the optimiser needs.
struct TuningProblem {
  SearchSpace space;
  Algorithm algorithm{Algorithm::kAuto};
  bool local_refine{true};
  long max_evals{200};
  double max_seconds{0.0};
  unsigned seed{1};
  KeepRuns keep_runs{KeepRuns::kBest};
  ParamMap fixed;        ///< reported with the best parameters
  size_t objectives{0};  ///< a multi-objective job's number of terms, else 0
  int threads{1};        ///< how many simulations run at once (sizes pagmo's batches)
  int local_starts{1};   ///< a refinement's optimisers, from as many distinct best points, in lockstep
};

/// One non-dominated evaluation of a multi-objective job.
struct ParetoPoint {
  long index{0};
  ParamMap params;  ///< searched parameters plus the fixed ones
  std::vector<double> objectives;
};

/// A spec checked once and turned into its problem: what a tuning job carries
/// from the request that made it to the thread that runs it, so nothing is
/// validated or resolved twice. Made by ResolveTuning.
struct ResolvedTuning {
  TuningSpec spec;
  TuningProblem problem;
};

/// ValidateTuningSpec + BuildSearchSpace (with the controller's named rules);
/// throws ConfigError naming the field.
ResolvedTuning ResolveTuning(TuningSpec spec);

struct TuneControl {
  TuningSink* sink{nullptr};
  const std::atomic<bool>* cancel{nullptr};
  std::vector<EvaluationRecord> prior;  ///< stored evaluations of an interrupted job, by index
  std::optional<EvaluationRecord> prior_baseline;
  double prior_seconds{0.0};  ///< wall time the earlier attempts took
  /// RunTuning: where the tasks over JobScenarios(spec) run; nullptr: on
  /// spec.threads threads here.
  TaskEvaluator* evaluator{nullptr};
};

enum class TuningStatus { kDone, kCancelled };

struct TuningResult {
  TuningStatus status{TuningStatus::kDone};
  std::string stop_reason;               ///< "budget", "converged", "time_limit", "cancelled"
  std::optional<EvaluationRecord> best;  ///< lowest objective among feasible evaluations
  EvaluationRecord baseline;             ///< the objective at the defaults
  ParamMap best_params;                  ///< best's searched parameters plus the fixed ones (what to run with)
  long evaluations{0};                   ///< counted evaluations, replayed ones included
  long replayed{0};
  bool restarted_from_best{false};
  double seconds{0.0};  ///< wall time, earlier attempts included
  std::vector<ParetoPoint> pareto;  ///< multi-objective jobs: the non-dominated feasible evaluations, by index
  std::vector<EnsembleReport> ensembles;  ///< RunTuning: one per ensemble of the spec
};

/// Runs the search; throws ConfigError / std::runtime_error on failure (the
/// evaluations already reported to the sink stay valid for a resume).
TuningResult Tune(const TuningProblem& problem, Objective& objective, const TuneControl& control = {});

/// SimulationObjective on control.evaluator (else spec.threads threads) +
/// Tune, then the ensemble reports (the held-out ensembles simulated on the
/// same evaluator unless cancelled).
TuningResult RunTuning(const ResolvedTuning& tuning, const TuneControl& control = {});
/// ResolveTuning + the above (the tests' and benchmarks' one call).
TuningResult RunTuning(const TuningSpec& spec, const TuneControl& control = {});

}  // namespace vt
