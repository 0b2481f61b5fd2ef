#pragma once
/// The auto-tuner: a driver over the Optimizer interface (optimizer.h) that
/// runs the stages of a job (stage_plan.h) with NLopt 2.7.1 and pagmo2
/// (docs/tuning.md).
///
/// Stages. A pagmo algorithm (pagmo_optimizer.h) runs alone for the whole
/// budget; a local NLopt algorithm runs alone from the defaults; a global one
/// (GN_*) with local_refine, and `auto` (GN_DIRECT_L then LN_BOBYQA), spend
/// kGlobalShare of the budget globally, then refine locally from the best
/// point (LN_BOBYQA, or LN_COBYLA when the spec has constraints), or from the
/// defaults when their baseline beat every global evaluation. With
/// local_starts k > 1 the refinement is k local optimisers from the k best
/// distinct points, stepped in lockstep (lockstep_refinement.h).
///
/// Constraints. Every simulated point is within the bounds and meets every
/// constraint (candidate.h). GN_ISRES and LN_COBYLA also get the constraints
/// as NLopt inequality constraints; every other algorithm sees objective x
/// (1 + kConstraintPenalty x violation) instead.
///
/// Determinism. The scenarios of a point run in parallel and are combined in
/// scenario order; points an optimiser will ask for later are simulated
/// ahead together with the ones it asks for now (nlopt_optimizer.h,
/// pagmo_optimizer.h), but every optimiser is told exact values in its own
/// request order, so the sequence of points and values, and so the result, is
/// the same for a seed whatever the thread count. A stochastic NLopt stage
/// calls nlopt::srand(seed + stage) on its optimiser's thread (Debian's
/// libnlopt keeps its Mersenne-Twister state thread-local), so concurrent
/// jobs do not disturb it. A max_seconds limit is the one input that makes a
/// run depend on speed.
///
/// Cancellation. The flag is checked before each evaluation and each
/// scenario; once set, no new simulation starts and the stage ends (its
/// optimiser is stopped with nlopt_force_stop, or simply not asked again).
/// Any other error ends the stage the same way and is rethrown by Tune.
///
/// Resume: replay (replay_log.h). If the requested point ever differs from
/// the stored one, the job restarts from the best stored point with the
/// local algorithm and the budget that remains (stage "restart"); all stored
/// evaluations still count.
#include <atomic>
#include <optional>
#include <vector>

#include "ensemble_report.h"
#include "evaluation.h"
#include "objective.h"
#include "pareto_front.h"
#include "search_space.h"
#include "task_evaluator.h"
#include "tuning_problem.h"
#include "tuning_spec.h"

namespace vt {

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
