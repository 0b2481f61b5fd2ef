#include "tuner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <nlopt.hpp>
#include <stdexcept>

#include "engine/config_error.h"
#include "engine/controller_registry.h"

namespace vt {
namespace {

using Clock = std::chrono::steady_clock;

nlopt::algorithm NloptAlgorithm(Algorithm a) {
  switch (a) {
    case Algorithm::kDirectL:
      return nlopt::GN_DIRECT_L;
    case Algorithm::kCrs2Lm:
      return nlopt::GN_CRS2_LM;
    case Algorithm::kIsres:
      return nlopt::GN_ISRES;
    case Algorithm::kEsch:
      return nlopt::GN_ESCH;
    case Algorithm::kBobyqa:
      return nlopt::LN_BOBYQA;
    case Algorithm::kNelderMead:
      return nlopt::LN_NELDERMEAD;
    case Algorithm::kSbplx:
      return nlopt::LN_SBPLX;
    case Algorithm::kCobyla:
      return nlopt::LN_COBYLA;
    case Algorithm::kAuto:
      break;
  }
  return nlopt::GN_DIRECT_L;
}

struct Stage {
  std::string name;
  Algorithm algorithm;
  long end;        ///< the evaluation count at which the stage stops
  bool from_best;  ///< start at the best point so far, else at the defaults
};

double Seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

/// Why the objective stopped NLopt.
enum class StopCause { kNone, kBudget, kTime, kCancel, kReplayMismatch, kError };

class TuningRun {
 public:
  TuningRun(const TuningProblem& problem, Objective& objective, const TuneControl& control)
      : p_(problem), objective_(objective), control_(control), cancel_(control.cancel ? *control.cancel : no_cancel_) {}

  TuningResult Run() {
    start_ = Clock::now();
    result_.baseline = control_.prior_baseline ? *control_.prior_baseline : EvaluateBaseline();
    if (!control_.prior_baseline && control_.sink) control_.sink->OnBaseline(result_.baseline);
    if (cancel_.load()) return Finish(StopCause::kCancel);

    std::vector<Stage> stages = PlanStages(p_.algorithm);
    StopCause cause = StopCause::kNone;
    for (size_t s = 0; s < stages.size() && cause == StopCause::kNone; ++s) {
      cause = RunStage(stages[s], static_cast<unsigned>(s));
      if (cause == StopCause::kBudget && done_ < p_.max_evals) cause = StopCause::kNone;
      if (converged_ && s + 1 < stages.size()) converged_ = false;  // the next stage takes the rest
    }
    if (cause == StopCause::kReplayMismatch) {
      // The stored path cannot be followed: count every stored evaluation and
      // go on locally from the best of them.
      for (size_t i = replay_next_; i < control_.prior.size(); ++i) CountPrior(control_.prior[i]);
      replay_next_ = control_.prior.size();
      result_.restarted_from_best = true;
      const Stage restart{"restart", LocalAlgorithm(), p_.max_evals, true};
      cause = done_ < p_.max_evals ? RunStage(restart, static_cast<unsigned>(stages.size())) : StopCause::kBudget;
    }
    if (cause == StopCause::kError) std::rethrow_exception(error_);
    return Finish(cause);
  }

  /// The NLopt objective: never lets anything but nlopt::forced_stop escape.
  double Objective(unsigned n, const double* x, const std::string& stage, bool native_constraints) {
    (void)n;
    try {
      if (cancel_.load()) return Stop(StopCause::kCancel);
      if (done_ >= p_.max_evals) return Stop(StopCause::kBudget);
      if (p_.max_seconds > 0.0 && control_.prior_seconds + Seconds(start_) >= p_.max_seconds)
        return Stop(StopCause::kTime);
      return Evaluate(x, stage, native_constraints);
    } catch (const nlopt::forced_stop&) {
      throw;
    } catch (...) {
      error_ = std::current_exception();
      return Stop(StopCause::kError);
    }
  }

  double Constraint(size_t i, const double* x) const {
    // Pure arithmetic on finite inputs; the guard keeps the promise anyway.
    try {
      return p_.space.ConstraintValue(i, p_.space.ToParams(x));
    } catch (...) {
      return 0.0;
    }
  }

 private:
  [[noreturn]] double Stop(StopCause cause) {
    stop_ = cause;
    throw nlopt::forced_stop();
  }

  Algorithm LocalAlgorithm() const {
    if (!IsGlobal(p_.algorithm) && p_.algorithm != Algorithm::kAuto) return p_.algorithm;
    return p_.space.constraints().empty() ? Algorithm::kBobyqa : Algorithm::kCobyla;
  }

  std::vector<Stage> PlanStages(Algorithm a) const {
    if (!IsGlobal(a) && a != Algorithm::kAuto) return {{"local", a, p_.max_evals, false}};
    const Algorithm global = a == Algorithm::kAuto ? Algorithm::kDirectL : a;
    const bool refine = a == Algorithm::kAuto || p_.local_refine;
    const long global_end = static_cast<long>(std::llround(kGlobalShare * static_cast<double>(p_.max_evals)));
    // BOBYQA needs 2n + 1 points for its first model: refine only with room for more.
    const long min_local = 2 * static_cast<long>(p_.space.size()) + 4;
    if (!refine || p_.max_evals - global_end < min_local) return {{"global", global, p_.max_evals, false}};
    return {{"global", global, global_end, false}, {"local", LocalAlgorithm(), p_.max_evals, true}};
  }

  StopCause RunStage(const Stage& stage, unsigned stage_index) {
    if (done_ >= stage.end) return StopCause::kNone;
    if (control_.sink) control_.sink->OnStage(stage.name, AlgorithmName(stage.algorithm), stage.end);
    const unsigned n = static_cast<unsigned>(p_.space.size());
    nlopt::opt opt(NloptAlgorithm(stage.algorithm), n);
    opt.set_lower_bounds(std::vector<double>(n, 0.0));
    opt.set_upper_bounds(std::vector<double>(n, 1.0));
    opt.set_maxeval(static_cast<int>(stage.end - done_));
    const bool native = SupportsInequalityConstraints(stage.algorithm) && !p_.space.constraints().empty();
    StageContext ctx{this, stage.name, native};
    opt.set_min_objective(&TuningRun::ObjectiveTrampoline, &ctx);
    std::vector<ConstraintContext> cctx;
    if (native) {
      cctx.reserve(p_.space.constraints().size());
      for (size_t i = 0; i < p_.space.constraints().size(); ++i) cctx.push_back({this, i});
      for (ConstraintContext& c : cctx) opt.add_inequality_constraint(&TuningRun::ConstraintTrampoline, &c, 1e-9);
    }
    if (!IsGlobal(stage.algorithm)) {
      opt.set_xtol_abs(1e-7);
      opt.set_initial_step(stage.from_best ? 0.05 : 0.1);
    }
    if (IsStochastic(stage.algorithm)) nlopt::srand(p_.seed + stage_index);

    // A refinement starts from the best point so far, or from the defaults
    // when the baseline beat every evaluation (the result is then never worse).
    const bool best_beats_defaults = result_.best && result_.best->objective <= result_.baseline.objective;
    std::vector<double> x =
        p_.space.ToUnit(stage.from_best && best_beats_defaults ? WithBase(result_.best->params) : p_.space.base());
    double f = 0.0;
    stop_ = StopCause::kNone;
    try {
      const nlopt::result r = opt.optimize(x, f);
      if (r == nlopt::XTOL_REACHED || r == nlopt::FTOL_REACHED || r == nlopt::SUCCESS || r == nlopt::STOPVAL_REACHED) {
        converged_ = true;
      }
      return done_ >= p_.max_evals ? StopCause::kBudget : StopCause::kNone;
    } catch (const nlopt::forced_stop&) {
      return stop_ == StopCause::kNone ? StopCause::kBudget : stop_;
    } catch (const nlopt::roundoff_limited&) {
      converged_ = true;  // the local model cannot make progress: as good as converged
      return StopCause::kNone;
    } catch (const std::exception& e) {
      if (stop_ == StopCause::kError) return stop_;
      throw std::runtime_error(std::string("NLopt ") + AlgorithmName(stage.algorithm) + ": " + e.what());
    }
  }

  ParamMap WithBase(const ParamMap& searched) const {
    ParamMap all = p_.space.base();
    for (const auto& [k, v] : searched) all[k] = v;
    return all;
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

  void CountPrior(const EvaluationRecord& e) {
    ++done_;
    ++result_.replayed;
    if (e.feasible && (!result_.best || e.objective < result_.best->objective)) result_.best = e;
  }

  double Evaluate(const double* x, const std::string& stage, bool native_constraints) {
    const ParamMap requested = p_.space.ToParams(x);
    ParamMap params = requested;
    const double violation = p_.space.Violation(requested);
    const bool feasible = p_.space.Project(params);

    if (replay_next_ < control_.prior.size()) {
      const EvaluationRecord& stored = control_.prior[replay_next_];
      if (stored.params != p_.space.Searched(params)) return Stop(StopCause::kReplayMismatch);
      ++replay_next_;
      CountPrior(stored);
      return stored.search_value;
    }

    const auto t0 = Clock::now();
    EvaluationRecord e;
    e.index = done_;
    e.stage = stage;
    e.params = p_.space.Searched(params);
    if (violation > 0.0) e.requested = p_.space.Searched(requested);
    e.feasible = feasible;
    if (feasible) {
      std::optional<EvaluationOutcome> out = objective_.Evaluate(params, p_.keep_runs == KeepRuns::kAll, cancel_);
      if (!out) return Stop(StopCause::kCancel);  // cut short: not counted, not stored
      e.objective = out->objective;
      e.diverged = out->diverged;
      e.scenarios = std::move(out->scenarios);
      e.search_value = native_constraints ? e.objective : e.objective * (1.0 + kConstraintPenalty * violation);
    } else {
      e.objective = e.search_value = 2.0 * kDivergencePenalty * (1.0 + violation);
    }
    e.seconds = Seconds(t0);
    ++done_;
    ++fresh_;
    const bool improved = feasible && (!result_.best || e.objective < result_.best->objective);
    e.best_index = improved ? e.index : (result_.best ? result_.best->index : -1);
    e.best_objective = improved ? e.objective : (result_.best ? result_.best->objective : e.objective);
    if (improved) result_.best = e;
    if (control_.sink) control_.sink->OnEvaluation(e, Progress(stage));
    if (improved) {
      for (ScenarioOutcome& s : result_.best->scenarios) s.record = Record{};  // metrics only in memory
    }
    return e.search_value;
  }

  TuningProgress Progress(const std::string& stage) const {
    TuningProgress pr;
    pr.done = done_;
    pr.budget = p_.max_evals;
    pr.best_index = result_.best ? result_.best->index : -1;
    pr.best_objective = result_.best ? result_.best->objective : 0.0;
    const double elapsed = Seconds(start_);
    pr.elapsed_seconds = control_.prior_seconds + elapsed;
    pr.eta_seconds =
        fresh_ > 0 ? elapsed / static_cast<double>(fresh_) * static_cast<double>(p_.max_evals - done_) : 0.0;
    pr.stage = stage;
    return pr;
  }

  TuningResult Finish(StopCause cause) {
    result_.evaluations = done_;
    result_.status = cause == StopCause::kCancel ? TuningStatus::kCancelled : TuningStatus::kDone;
    result_.stop_reason = cause == StopCause::kCancel          ? "cancelled"
                          : cause == StopCause::kTime          ? "time_limit"
                          : converged_ && done_ < p_.max_evals ? "converged"
                                                               : "budget";
    if (result_.best) {
      result_.best_params = result_.best->params;
      for (const auto& [k, v] : p_.fixed) result_.best_params[k] = v;
      if (p_.keep_runs == KeepRuns::kBest && cause != StopCause::kCancel && control_.sink) {
        EvaluationRecord kept = *result_.best;
        if (auto out = objective_.Evaluate(WithBase(kept.params), true, cancel_))
          kept.scenarios = std::move(out->scenarios);
        control_.sink->OnBestRuns(kept);
      }
    }
    result_.seconds = control_.prior_seconds + Seconds(start_);
    return result_;
  }

  struct StageContext {
    TuningRun* run;
    std::string stage;
    bool native;
  };
  struct ConstraintContext {
    TuningRun* run;
    size_t index;
  };
  static double ObjectiveTrampoline(unsigned n, const double* x, double* grad, void* data) {
    (void)grad;  // derivative-free algorithms only
    auto* ctx = static_cast<StageContext*>(data);
    return ctx->run->Objective(n, x, ctx->stage, ctx->native);
  }
  static double ConstraintTrampoline(unsigned n, const double* x, double* grad, void* data) {
    (void)n, (void)grad;
    auto* ctx = static_cast<ConstraintContext*>(data);
    return ctx->run->Constraint(ctx->index, x);
  }

 private:
  const TuningProblem& p_;
  ::vt::Objective& objective_;
  const TuneControl& control_;
  static inline const std::atomic<bool> no_cancel_{false};
  const std::atomic<bool>& cancel_;
  Clock::time_point start_;
  TuningResult result_;
  long done_{0}, fresh_{0};
  size_t replay_next_{0};
  bool converged_{false};
  StopCause stop_{StopCause::kNone};
  std::exception_ptr error_;
};

}  // namespace

TuningProblem ResolveTuningProblem(const TuningSpec& spec) {
  ValidateTuningSpec(spec);
  // Start point and bounds from the defaults derived for the first scenario's vessel and reference.
  const ControllerInfo& info = FindController(spec.controller);
  return TuningProblem{BuildSearchSpace(spec, info.schema_for(GainContextFor(spec.scenarios.front()))),
                       spec.algorithm,
                       spec.local_refine,
                       spec.max_evals,
                       spec.max_seconds,
                       spec.seed,
                       spec.keep_runs,
                       spec.fixed};
}

TuningResult Tune(const TuningProblem& problem, Objective& objective, const TuneControl& control) {
  TuningRun run(problem, objective, control);
  return run.Run();
}

TuningResult RunTuning(const TuningSpec& spec, const TuneControl& control) {
  const TuningProblem problem = ResolveTuningProblem(spec);
  SimulationObjective objective(spec.controller, spec.scenarios, spec.objective, spec.threads);
  return Tune(problem, objective, control);
}

}  // namespace vt
