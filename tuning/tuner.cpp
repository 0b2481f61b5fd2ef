#include "tuner.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "evaluation_ledger.h"
#include "lockstep_refinement.h"
#include "nlopt_lookahead.h"
#include "nlopt_optimizer.h"
#include "pagmo_optimizer.h"
#include "stage_plan.h"

namespace vt {
namespace {

/// The driver: runs the stages of the plan, each an Optimizer asked for
/// points that the ledger evaluates, counts and reports, and told back.
class TuningRun {
 public:
  TuningRun(const TuningProblem& problem, Objective& objective, const TuneControl& control)
      : p_(problem), objective_(objective), control_(control), ledger_(problem, objective, control) {}

  TuningResult Run() {
    result_.baseline = ledger_.Baseline();
    if (ledger_.cancel().load()) return Finish(StopCause::kCancel);
    const std::vector<Stage> stages = PlanStages(p_);
    StopCause cause = StopCause::kNone;
    for (size_t s = 0; s < stages.size() && cause == StopCause::kNone; ++s) {
      cause = RunStage(stages[s], static_cast<unsigned>(s));
      if (cause == StopCause::kBudget && ledger_.Done() < p_.max_evals) cause = StopCause::kNone;
      if (converged_ && s + 1 < stages.size()) converged_ = false;  // the next stage takes the rest
    }
    if (cause == StopCause::kReplayMismatch) {
      // The stored path cannot be followed: count every stored evaluation and
      // go on locally from the best of them.
      ledger_.AbandonReplay();
      result_.restarted_from_best = true;
      cause = ledger_.Remaining() > 0 ? RunStage(RestartStage(p_), static_cast<unsigned>(stages.size()))
                                      : StopCause::kBudget;
    }
    if (cause == StopCause::kError) std::rethrow_exception(ledger_.error());
    return Finish(cause);
  }

 private:
  bool NativeConstraints(Algorithm a) const {
    return SupportsInequalityConstraints(a) && !p_.space.constraints().empty();
  }

  /// Ask -> evaluate -> tell until the stage's optimiser ends or the stage is stopped.
  StopCause RunStage(const Stage& stage, unsigned stage_index) {
    if (ledger_.Done() >= stage.end) return StopCause::kNone;
    if (control_.sink) control_.sink->OnStage(stage.name, AlgorithmName(stage.algorithm), stage.end);
    const std::unique_ptr<Optimizer> optimizer = MakeOptimizer(stage, stage_index);
    const bool native = NativeConstraints(stage.algorithm);
    ledger_.ClearStop();
    std::vector<Told> told;
    while (ledger_.stop() == StopCause::kNone) {
      std::optional<Batch> batch = optimizer->Ask(ledger_);
      if (!batch || !ledger_.SimulateAhead(batch->ahead)) break;
      told.clear();
      for (const Point& x : batch->points) {
        std::optional<Told> t = ledger_.Evaluate(x, stage.name, native);
        if (!t) break;
        told.push_back(std::move(*t));
      }
      if (ledger_.stop() == StopCause::kNone) optimizer->Tell(told);
    }
    ledger_.Forget(optimizer->Unused());
    if (ledger_.stop() != StopCause::kNone) return ledger_.stop();
    converged_ = optimizer->Converged();
    return ledger_.Remaining() <= 0 ? StopCause::kBudget : StopCause::kNone;
  }

  std::unique_ptr<Optimizer> MakeOptimizer(const Stage& stage, unsigned stage_index) const {
    const CandidateRecords& records = ledger_.records();
    const std::vector<double> start = ledger_.best().StartPoint(stage.from_best, result_.baseline, records, p_.space);
    if (IsPagmo(stage.algorithm)) {
      const PagmoStageOptions options{.algorithm = stage.algorithm,
                                      .dimension = p_.space.size(),
                                      .objectives = std::max<size_t>(1, p_.objectives),
                                      .seed = p_.seed + stage_index,
                                      .max_evals = p_.max_evals,
                                      .start = start,
                                      .threads = p_.threads};
      return std::make_unique<PagmoOptimizer>(options, records);
    }
    const NloptStageSettings settings{.algorithm = stage.algorithm,
                                      .maxeval = stage.end - ledger_.Done(),
                                      .native_constraints = NativeConstraints(stage.algorithm),
                                      .from_best = stage.from_best};
    if (stage.starts > 1) {
      std::vector<Point> starts = ledger_.best().StartPoints(static_cast<size_t>(stage.starts), records, p_.space);
      if (starts.size() > 1) return std::make_unique<LockstepRefinement>(p_.space, settings, std::move(starts));
    }
    const double baseline = result_.baseline.search_value;
    NloptOptimizerOptions options{
        .settings = settings,
        .x0 = start,
        .seed = IsStochastic(stage.algorithm) ? std::optional<unsigned>(p_.seed + stage_index) : std::nullopt,
        .max_lookahead = MaxLookahead(p_.threads, objective_.TasksPerEvaluation()),
        .end = stage.end,
        .guess = std::isfinite(baseline) && baseline > 0.0 ? baseline : 1.0};
    return std::make_unique<NloptOptimizer>(p_.space, std::move(options));
  }

  TuningResult Finish(StopCause cause) {
    const long done = ledger_.Done();
    result_.evaluations = done;
    result_.replayed = ledger_.replayed();
    result_.status = cause == StopCause::kCancel ? TuningStatus::kCancelled : TuningStatus::kDone;
    result_.stop_reason = cause == StopCause::kCancel         ? "cancelled"
                          : cause == StopCause::kTime         ? "time_limit"
                          : converged_ && done < p_.max_evals ? "converged"
                                                              : "budget";
    result_.pareto = ledger_.front().Take(p_.fixed);
    result_.best = ledger_.best().best();
    if (result_.best) {
      result_.best_params = result_.best->params;
      for (const auto& [k, v] : p_.fixed) result_.best_params[k] = v;
      if (p_.keep_runs == KeepRuns::kBest && cause != StopCause::kCancel && control_.sink) {
        EvaluationRecord kept = *result_.best;
        if (auto out = objective_.Evaluate(ledger_.records().WithBase(kept.params), true, ledger_.cancel()))
          kept.scenarios = std::move(out->scenarios);
        control_.sink->OnBestRuns(kept);
      }
    }
    result_.seconds = ledger_.Seconds();
    return result_;
  }

  const TuningProblem& p_;
  Objective& objective_;
  const TuneControl& control_;
  EvaluationLedger ledger_;
  TuningResult result_;
  bool converged_{false};
};

}  // namespace

TuningResult Tune(const TuningProblem& problem, Objective& objective, const TuneControl& control) {
  TuningRun run(problem, objective, control);
  return run.Run();
}

}  // namespace vt
