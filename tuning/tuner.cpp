#include "tuner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <map>
#include <memory>
#include <stdexcept>

#include "best_so_far.h"
#include "candidate.h"
#include "engine/config_error.h"
#include "engine/controller_registry.h"
#include "lockstep_refinement.h"
#include "nlopt_lookahead.h"
#include "nlopt_optimizer.h"
#include "optimizer.h"
#include "pagmo_optimizer.h"
#include "pareto_front.h"
#include "replay_log.h"
#include "stage_plan.h"

namespace vt {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

/// Why a stage stopped before its optimiser ended.
enum class StopCause { kNone, kBudget, kTime, kCancel, kReplayMismatch, kError };

/// The driver: runs the stages of the plan, each an Optimizer asked for
/// points that are evaluated (replayed, taken from what was simulated ahead,
/// or simulated now), counted, reported to the sink and told back.
class TuningRun final : public PointBoard {
 public:
  TuningRun(const TuningProblem& problem, Objective& objective, const TuneControl& control)
      : p_(problem),
        objective_(objective),
        control_(control),
        cancel_(control.cancel ? *control.cancel : no_cancel_),
        records_(problem.space, problem.objectives),
        replay_(control.prior),
        best_(problem.local_starts > 1),
        front_(problem.objectives) {}

  TuningResult Run() {
    start_ = Clock::now();
    result_.baseline = control_.prior_baseline ? *control_.prior_baseline : EvaluateBaseline();
    if (!control_.prior_baseline && control_.sink) control_.sink->OnBaseline(result_.baseline);
    best_.OfferDefaults(result_.baseline);
    if (cancel_.load()) return Finish(StopCause::kCancel);

    const std::vector<Stage> stages = PlanStages(p_);
    StopCause cause = StopCause::kNone;
    for (size_t s = 0; s < stages.size() && cause == StopCause::kNone; ++s) {
      cause = RunStage(stages[s], static_cast<unsigned>(s));
      if (cause == StopCause::kBudget && done_ < p_.max_evals) cause = StopCause::kNone;
      if (converged_ && s + 1 < stages.size()) converged_ = false;  // the next stage takes the rest
    }
    if (cause == StopCause::kReplayMismatch) {
      // The stored path cannot be followed: count every stored evaluation and
      // go on locally from the best of them.
      for (const EvaluationRecord& e : replay_.Abandon()) CountReplayed(e);
      result_.restarted_from_best = true;
      cause = done_ < p_.max_evals ? RunStage(RestartStage(p_), static_cast<unsigned>(stages.size()))
                                   : StopCause::kBudget;
    }
    if (cause == StopCause::kError) std::rethrow_exception(error_);
    return Finish(cause);
  }

  // PointBoard: what the optimisers may look up.
  std::optional<double> KnownValue(const Point& x, bool native) const override {
    const Candidate c = records_.Resolve(x.data());
    if (!c.feasible) return records_.Record(c, nullptr, "", native).search_value;
    const auto it = ahead_.find(x);
    if (it == ahead_.end()) return std::nullopt;
    return CandidateRecords::SearchValue(c, it->second.outcome, native);
  }
  std::optional<std::vector<double>> KnownVector(const Point& x, size_t later) const override {
    const Candidate c = records_.Resolve(x.data());
    if (const EvaluationRecord* stored = replay_.Peek(later)) {
      if (records_.Replays(*stored, c)) return records_.SearchVector(*stored);
      return std::nullopt;  // the real request ends the replay there
    }
    if (!c.feasible) return records_.SearchVector(records_.Record(c, nullptr, "", false));
    const auto it = ahead_.find(x);
    if (it == ahead_.end()) return std::nullopt;
    return records_.SearchVector(records_.Record(c, &it->second.outcome, "", false));
  }
  size_t Replaying() const override { return replay_.pending(); }
  long Done() const override { return done_; }
  long Remaining() const override { return p_.max_evals - done_; }
  void Forget(std::span<const Point> points) override {
    for (const Point& y : points) ahead_.erase(y);
  }

 private:
  bool NativeConstraints(Algorithm a) const {
    return SupportsInequalityConstraints(a) && !p_.space.constraints().empty();
  }

  /// Asks the stage's optimiser for points until it ends or the stage is stopped.
  StopCause RunStage(const Stage& stage, unsigned stage_index) {
    if (done_ >= stage.end) return StopCause::kNone;
    if (control_.sink) control_.sink->OnStage(stage.name, AlgorithmName(stage.algorithm), stage.end);
    const std::unique_ptr<Optimizer> optimizer = MakeOptimizer(stage, stage_index);
    const bool native = NativeConstraints(stage.algorithm);
    stop_ = StopCause::kNone;
    std::vector<Told> told;
    while (stop_ == StopCause::kNone) {
      std::optional<Batch> batch = optimizer->Ask(*this);
      if (!batch) break;
      if (!SimulateAhead(batch->ahead)) break;
      told.clear();
      for (const Point& x : batch->points) {
        std::optional<Told> t = Evaluate(x, stage.name, native);
        if (!t) break;
        told.push_back(std::move(*t));
      }
      if (stop_ == StopCause::kNone) optimizer->Tell(told);
    }
    Forget(optimizer->Unused());
    if (stop_ != StopCause::kNone) return stop_;
    converged_ = optimizer->Converged();
    return done_ >= p_.max_evals ? StopCause::kBudget : StopCause::kNone;
  }

  std::unique_ptr<Optimizer> MakeOptimizer(const Stage& stage, unsigned stage_index) const {
    const std::vector<double> start =
        best_.StartPoint(stage.from_best, result_.baseline, records_, p_.space);
    if (IsPagmo(stage.algorithm)) {
      const PagmoStageOptions options{.algorithm = stage.algorithm,
                                      .dimension = p_.space.size(),
                                      .objectives = std::max<size_t>(1, p_.objectives),
                                      .seed = p_.seed + stage_index,
                                      .max_evals = p_.max_evals,
                                      .start = start,
                                      .threads = p_.threads};
      return std::make_unique<PagmoOptimizer>(options, records_);
    }
    const NloptStageSettings settings{.algorithm = stage.algorithm,
                                      .maxeval = stage.end - done_,
                                      .native_constraints = NativeConstraints(stage.algorithm),
                                      .from_best = stage.from_best};
    if (stage.starts > 1) {
      std::vector<Point> starts = best_.StartPoints(static_cast<size_t>(stage.starts), records_, p_.space);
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

  std::nullopt_t Stop(StopCause cause) {
    stop_ = cause;
    return std::nullopt;
  }

  /// The next counted evaluation, or nullopt when the stage must stop (stop_ says why).
  std::optional<Told> Evaluate(const Point& x, const std::string& stage, bool native) {
    if (cancel_.load()) return Stop(StopCause::kCancel);
    if (done_ >= p_.max_evals) return Stop(StopCause::kBudget);
    if (p_.max_seconds > 0.0 && control_.prior_seconds + Seconds(start_) >= p_.max_seconds)
      return Stop(StopCause::kTime);
    try {
      return Next(x, stage, native);
    } catch (...) {
      error_ = std::current_exception();
      return Stop(StopCause::kError);
    }
  }

  /// The record of the point an optimiser asks for next: replayed from the
  /// store, taken from what was simulated ahead, or simulated now.
  std::optional<Told> Next(const Point& x, const std::string& stage, bool native) {
    const Candidate c = records_.Resolve(x.data());
    if (const EvaluationRecord* stored = replay_.Peek()) {
      if (!records_.Replays(*stored, c)) return Stop(StopCause::kReplayMismatch);
      replay_.Advance();
      CountReplayed(*stored);
      return Told{.record = *stored};
    }
    const auto t0 = Clock::now();
    Told t;
    if (c.feasible) {
      std::optional<EvaluationOutcome> out;
      double seconds = 0.0;
      if (auto it = ahead_.find(x); it != ahead_.end()) {
        t.ahead = true;
        out = std::move(it->second.outcome);
        seconds = it->second.seconds;
        ahead_.erase(it);
      } else {
        out = objective_.Evaluate(c.params, p_.keep_runs == KeepRuns::kAll, cancel_);
        if (!out) return Stop(StopCause::kCancel);  // cut short: not counted, not stored
        seconds = Seconds(t0);
      }
      t.record = records_.Record(c, &*out, stage, native);
      t.record.seconds = seconds;
    } else {
      t.record = records_.Record(c, nullptr, stage, native);
      t.record.seconds = Seconds(t0);
    }
    EvaluationRecord& e = t.record;
    e.index = done_;
    ++done_;
    ++fresh_;
    best_.Stamp(e);
    const bool improved = best_.Offer(e);
    front_.Offer(e);
    if (control_.sink) control_.sink->OnEvaluation(e, Progress(stage));
    if (improved) best_.DropRecords();  // metrics only in memory
    return t;
  }

  void CountReplayed(const EvaluationRecord& e) {
    ++done_;
    ++result_.replayed;
    best_.Offer(e);
    front_.Offer(e);
  }

  /// Simulates these points together so that Next finds them; false when
  /// that failed (stop_ says so).
  bool SimulateAhead(const std::vector<Point>& xs) {
    std::vector<ParamMap> batch;
    std::vector<Point> keys;
    for (const Point& x : xs) {
      if (ahead_.count(x) || std::find(keys.begin(), keys.end(), x) != keys.end()) continue;
      Candidate c = records_.Resolve(x.data());
      if (!c.feasible) continue;
      batch.push_back(std::move(c.params));
      keys.push_back(x);
    }
    if (batch.empty() || cancel_.load()) return true;
    try {
      const auto t0 = Clock::now();
      std::vector<std::optional<EvaluationOutcome>> outs =
          objective_.EvaluateBatch(batch, p_.keep_runs == KeepRuns::kAll, cancel_);
      const double each = Seconds(t0) / static_cast<double>(batch.size());
      for (size_t i = 0; i < keys.size(); ++i) {
        if (outs[i]) ahead_.emplace(keys[i], Ahead{std::move(*outs[i]), each});
      }
      return true;
    } catch (...) {
      error_ = std::current_exception();
      Stop(StopCause::kError);
      return false;
    }
  }

  EvaluationRecord EvaluateBaseline() {
    EvaluationRecord b;
    b.index = -1;
    b.stage = "baseline";
    b.params = p_.space.Searched(p_.space.base());
    const auto t0 = Clock::now();
    std::optional<EvaluationOutcome> out = objective_.Evaluate(p_.space.base(), false, cancel_);
    if (out) {
      b.objective = b.search_value = out->objective;
      b.diverged = out->diverged;
      b.scenarios = std::move(out->scenarios);
    }
    b.seconds = Seconds(t0);
    return b;
  }

  TuningProgress Progress(const std::string& stage) const {
    const std::optional<EvaluationRecord>& best = best_.best();
    const double elapsed = Seconds(start_);
    return {.done = done_,
            .budget = p_.max_evals,
            .best_objective = best ? best->objective : 0.0,
            .best_index = best ? best->index : -1,
            .elapsed_seconds = control_.prior_seconds + elapsed,
            .eta_seconds = fresh_ > 0 ? elapsed / static_cast<double>(fresh_) *
                                            static_cast<double>(p_.max_evals - done_)
                                      : 0.0,
            .stage = stage};
  }

  TuningResult Finish(StopCause cause) {
    result_.evaluations = done_;
    result_.status = cause == StopCause::kCancel ? TuningStatus::kCancelled : TuningStatus::kDone;
    result_.stop_reason = cause == StopCause::kCancel          ? "cancelled"
                          : cause == StopCause::kTime          ? "time_limit"
                          : converged_ && done_ < p_.max_evals ? "converged"
                                                               : "budget";
    result_.pareto = front_.Take(p_.fixed);
    result_.best = best_.best();
    if (result_.best) {
      result_.best_params = result_.best->params;
      for (const auto& [k, v] : p_.fixed) result_.best_params[k] = v;
      if (p_.keep_runs == KeepRuns::kBest && cause != StopCause::kCancel && control_.sink) {
        EvaluationRecord kept = *result_.best;
        if (auto out = objective_.Evaluate(records_.WithBase(kept.params), true, cancel_))
          kept.scenarios = std::move(out->scenarios);
        control_.sink->OnBestRuns(kept);
      }
    }
    result_.seconds = control_.prior_seconds + Seconds(start_);
    return result_;
  }

  const TuningProblem& p_;
  ::vt::Objective& objective_;
  const TuneControl& control_;
  static inline const std::atomic<bool> no_cancel_{false};
  const std::atomic<bool>& cancel_;
  CandidateRecords records_;
  ReplayLog replay_;
  BestSoFar best_;
  ParetoFront front_;
  Clock::time_point start_;
  TuningResult result_;
  long done_{0}, fresh_{0};
  bool converged_{false};
  StopCause stop_{StopCause::kNone};
  std::exception_ptr error_;
  struct Ahead {
    EvaluationOutcome outcome;
    double seconds;  ///< the batch's wall time per candidate
  };
  std::map<Point, Ahead> ahead_;  ///< simulated ahead, by unit-cube point
};

}  // namespace
ResolvedTuning ResolveTuning(TuningSpec spec) {
  ValidateTuningSpec(spec);
  // Start point and bounds from the defaults derived for the first scenario's vessel and reference
  // (an ensemble's base when the spec has ensembles only).
  const ControllerInfo& info = FindController(spec.controller);
  const Scenario& first = spec.scenarios.empty() ? spec.ensembles.front().base : spec.scenarios.front();
  TuningProblem problem{.space = BuildSearchSpace(spec, info.schema_for(GainContextFor(first)), info.ratio_rules),
                        .algorithm = spec.algorithm,
                        .local_refine = spec.local_refine,
                        .max_evals = spec.max_evals,
                        .max_seconds = spec.max_seconds,
                        .seed = spec.seed,
                        .keep_runs = spec.keep_runs,
                        .fixed = spec.fixed,
                        .objectives = spec.objectives.size(),
                        .threads = spec.threads,
                        .local_starts = spec.local_starts};
  return ResolvedTuning{std::move(spec), std::move(problem)};
}

TuningResult Tune(const TuningProblem& problem, Objective& objective, const TuneControl& control) {
  TuningRun run(problem, objective, control);
  return run.Run();
}

namespace {

std::vector<EnsembleReport> ReportEnsembles(const TuningSpec& spec, const TuningProblem& problem,
                                            const TuningResult& result, TaskEvaluator& evaluator,
                                            const std::atomic<bool>& cancel) {
  std::vector<EnsembleReport> reports;
  if (!result.best) return reports;
  ParamMap best = problem.space.base();
  for (const auto& [k, v] : result.best->params) best[k] = v;
  size_t first = spec.scenarios.size();  // the samples follow the plain scenarios
  for (size_t k = 0; k < spec.ensembles.size(); ++k) {
    const ScenarioEnsemble& e = spec.ensembles[k];
    EnsembleReport r;
    r.base = e.base.name;
    r.samples = e.samples;
    r.seed = e.seed;
    r.held_out_seed = HeldOut(e).seed;
    r.metric = spec.objective.metric;
    auto slice = [&](const std::vector<ScenarioOutcome>& all) {
      return all.size() >= first + e.samples
                 ? std::vector<ScenarioOutcome>(all.begin() + first, all.begin() + first + e.samples)
                 : std::vector<ScenarioOutcome>{};
    };
    r.best = Distribute(e, r.metric, slice(result.best->scenarios));
    r.baseline = Distribute(e, r.metric, slice(result.baseline.scenarios));
    first += e.samples;
    if (result.status != TuningStatus::kCancelled) {
      SimulationObjective held(evaluator, HeldOutFirst(spec, k), 0, spec.objective, {}, {HeldOut(e)});
      auto outs = held.EvaluateBatch({best, problem.space.base()}, false, cancel);
      if (outs[0] && outs[1]) {
        r.has_held_out = true;
        r.held_out_best = Distribute(e, r.metric, outs[0]->scenarios);
        r.held_out_baseline = Distribute(e, r.metric, outs[1]->scenarios);
      }
    }
    reports.push_back(std::move(r));
  }
  return reports;
}

}  // namespace

TuningResult RunTuning(const TuningSpec& spec, const TuneControl& control) {
  return RunTuning(ResolveTuning(spec), control);
}

TuningResult RunTuning(const ResolvedTuning& tuning, const TuneControl& control) {
  const TuningSpec& spec = tuning.spec;
  const TuningProblem& problem = tuning.problem;
  std::unique_ptr<TaskEvaluator> local;
  if (!control.evaluator)
    local = std::make_unique<LocalEvaluator>(spec.controller, JobScenarios(spec), spec.objective, spec.threads);
  TaskEvaluator& evaluator = control.evaluator ? *control.evaluator : *local;
  SimulationObjective objective(evaluator, 0, spec.scenarios.size(), spec.objective, spec.objectives, spec.ensembles);
  TuningResult result = Tune(problem, objective, control);
  static const std::atomic<bool> never{false};
  result.ensembles = ReportEnsembles(spec, problem, result, evaluator, control.cancel ? *control.cancel : never);
  return result;
}

}  // namespace vt
