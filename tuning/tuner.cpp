#include "tuner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <memory>
#include <nlopt.hpp>
#include <pagmo/utils/multi_objective.hpp>
#include <stdexcept>

#include "engine/config_error.h"
#include "engine/controller_registry.h"
#include "nlopt_lockstep.h"
#include "nlopt_lookahead.h"
#include "pagmo_stage.h"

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
  int starts{1};   ///< from_best: how many optimisers start from the best distinct points, in lockstep
};

double Seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

/// Why the objective stopped NLopt.
enum class StopCause { kNone, kBudget, kTime, kCancel, kReplayMismatch, kError };

class TuningRun final : public GenerationEvaluator {
 public:
  TuningRun(const TuningProblem& problem, Objective& objective, const TuneControl& control)
      : p_(problem), objective_(objective), control_(control), cancel_(control.cancel ? *control.cancel : no_cancel_) {
    for (size_t i = 0; i < p_.space.constraints().size(); ++i) cctx_.push_back({this, i});
  }

  TuningResult Run() {
    start_ = Clock::now();
    result_.baseline = control_.prior_baseline ? *control_.prior_baseline : EvaluateBaseline();
    if (!control_.prior_baseline && control_.sink) control_.sink->OnBaseline(result_.baseline);
    Rank(result_.baseline.objective, std::numeric_limits<long>::max(), result_.baseline.params);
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
    try {
      if (cancel_.load()) return Stop(StopCause::kCancel);
      if (done_ >= p_.max_evals) return Stop(StopCause::kBudget);
      if (p_.max_seconds > 0.0 && control_.prior_seconds + Seconds(start_) >= p_.max_seconds)
        return Stop(StopCause::kTime);
      const double value = Next(x, stage, native_constraints).search_value;
      if (nlopt_stage_) {
        nlopt_stage_->xs.emplace_back(x, x + n);
        nlopt_stage_->values.push_back(value);
        nlopt_stage_->worst = std::max(nlopt_stage_->worst, value);
      }
      return value;
    } catch (const nlopt::forced_stop&) {
      throw;
    } catch (...) {
      error_ = std::current_exception();
      return Stop(StopCause::kError);
    }
  }

  // GenerationEvaluator: a pagmo stage's requests.
  std::vector<double> Fitness(const std::vector<double>& x) override {
    try {
      if (cancel_.load()) Stop(StopCause::kCancel);
      if (done_ >= p_.max_evals) Stop(StopCause::kBudget);
      if (p_.max_seconds > 0.0 && control_.prior_seconds + Seconds(start_) >= p_.max_seconds) Stop(StopCause::kTime);
      return SearchVector(Next(x.data(), pagmo_stage_, false));
    } catch (const nlopt::forced_stop&) {
      throw;
    } catch (...) {
      error_ = std::current_exception();
      Stop(StopCause::kError);
    }
  }

  std::optional<std::vector<double>> Known(const std::vector<double>& x, size_t position) override {
    const Candidate c = Resolve(x.data());
    const size_t r = replay_next_ + position;
    if (r < control_.prior.size()) {
      const EvaluationRecord& stored = control_.prior[r];
      if (Replayable(stored, c)) return SearchVector(stored);
      return std::nullopt;  // the real pass ends the replay there
    }
    if (!c.feasible) return SearchVector(MakeRecord(c, nullptr, pagmo_stage_, false));
    const auto it = prefetched_.find(x);
    if (it == prefetched_.end()) return std::nullopt;
    return SearchVector(MakeRecord(c, &it->second.outcome, pagmo_stage_, false));
  }

  void Prefetch(const std::vector<std::vector<double>>& xs) override {
    std::vector<ParamMap> batch;
    std::vector<std::vector<double>> keys;
    for (const std::vector<double>& x : xs) {
      if (prefetched_.count(x) || std::find(keys.begin(), keys.end(), x) != keys.end()) continue;
      Candidate c = Resolve(x.data());
      if (!c.feasible) continue;
      batch.push_back(std::move(c.params));
      keys.push_back(x);
    }
    if (batch.empty() || cancel_.load()) return;
    try {
      const auto t0 = Clock::now();
      std::vector<std::optional<EvaluationOutcome>> outs =
          objective_.EvaluateBatch(batch, p_.keep_runs == KeepRuns::kAll, cancel_);
      const double each = Seconds(t0) / static_cast<double>(batch.size());
      for (size_t i = 0; i < keys.size(); ++i) {
        if (outs[i]) prefetched_.emplace(keys[i], Prefetched{std::move(*outs[i]), each});
      }
    } catch (...) {
      error_ = std::current_exception();
      Stop(StopCause::kError);
    }
  }

  long Remaining() const override { return p_.max_evals - done_; }
  int Threads() const override { return p_.threads; }

  double Constraint(size_t i, const double* x) const {
    // Pure arithmetic on finite inputs; the guard keeps the promise anyway.
    try {
      return p_.space.ConstraintValue(i, p_.space.ToParams(x));
    } catch (...) {
      return 0.0;
    }
  }

 private:
  /// Throws the exception NLopt's wrapper turns into force_stop (the pagmo
  /// stage catches it too).
  [[noreturn]] double Stop(StopCause cause) {
    stop_ = cause;
    throw nlopt::forced_stop();
  }

  /// The points a stage asks for first that do not depend on each other's
  /// values: BOBYQA's first quadratic model interpolates x0 and x0 +- step
  /// along every axis (NLopt's npt = 2n + 1) before its first step.
  size_t KnownFirstBatch(Algorithm a) const { return a == Algorithm::kBobyqa ? 2 * p_.space.size() + 1 : 0; }

  Algorithm LocalAlgorithm() const {
    if (IsPagmo(p_.algorithm)) return p_.algorithm;  // a multi-objective job has no scalar refinement
    if (!IsGlobal(p_.algorithm) && p_.algorithm != Algorithm::kAuto) return p_.algorithm;
    return p_.space.constraints().empty() ? Algorithm::kBobyqa : Algorithm::kCobyla;
  }

  std::vector<Stage> PlanStages(Algorithm a) const {
    if (IsPagmo(a)) return {{"pagmo", a, p_.max_evals, false}};
    if (!IsGlobal(a) && a != Algorithm::kAuto) return {{"local", a, p_.max_evals, false}};
    const Algorithm global = a == Algorithm::kAuto ? Algorithm::kDirectL : a;
    const bool refine = a == Algorithm::kAuto || p_.local_refine;
    const long global_end = static_cast<long>(std::llround(kGlobalShare * static_cast<double>(p_.max_evals)));
    // BOBYQA needs 2n + 1 points for its first model: refine only with room for more.
    const long min_local = 2 * static_cast<long>(p_.space.size()) + 4;
    if (!refine || p_.max_evals - global_end < min_local) return {{"global", global, p_.max_evals, false}};
    return {{"global", global, global_end, false}, {"local", LocalAlgorithm(), p_.max_evals, true, p_.local_starts}};
  }

  StopCause RunStage(const Stage& stage, unsigned stage_index) {
    if (done_ >= stage.end) return StopCause::kNone;
    if (control_.sink) control_.sink->OnStage(stage.name, AlgorithmName(stage.algorithm), stage.end);
    if (IsPagmo(stage.algorithm)) return RunPagmo(stage, stage_index);
    if (stage.starts > 1) {
      std::vector<std::vector<double>> starts = StartPoints(static_cast<size_t>(stage.starts));
      if (starts.size() > 1) return RunLockstep(stage, std::move(starts));
    }
    const bool native = SupportsInequalityConstraints(stage.algorithm) && !p_.space.constraints().empty();
    const double guess = std::isfinite(result_.baseline.search_value) && result_.baseline.search_value > 0.0
                             ? result_.baseline.search_value
                             : 1.0;
    NloptStage st{&stage,
                  stage_index,
                  stage.end - done_,
                  native,
                  StartPoint(stage),
                  LookaheadDepth(MaxLookahead(p_.threads, objective_.TasksPerEvaluation()),
                                 KnownFirstBatch(stage.algorithm)),
                  {},
                  {},
                  guess,
                  {},
                  0};
    nlopt::opt opt = MakeOpt(st);
    StageContext ctx{this, stage.name, native};
    opt.set_min_objective(&TuningRun::ObjectiveTrampoline, &ctx);
    if (IsStochastic(stage.algorithm)) nlopt::srand(p_.seed + stage_index);

    nlopt_stage_ = &st;
    struct Leave {
      TuningRun* run;
      ~Leave() { run->EndNloptStage(); }
    } leave{this};
    std::vector<double> x = st.x0;
    double f = 0.0;
    stop_ = StopCause::kNone;
    try {
      if (NloptConverged(opt.optimize(x, f))) converged_ = true;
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

  /// What a lookahead needs to rerun an NLopt stage from its start.
  struct NloptStage {
    const Stage* stage;
    unsigned index;
    long maxeval;
    bool native;
    std::vector<double> x0;
    LookaheadDepth depth;
    std::vector<std::vector<double>> xs;  ///< every point the real run asked for, in order
    std::vector<double> values;           ///< what it was answered
    double worst{1.0};                    ///< the dry run's guess for an unknown point
    std::vector<std::vector<double>> speculated;  ///< the last lookahead's points
    size_t used{0};                               ///< how many of them the real run took
  };

  /// The stage's optimiser without its objective: the real run and every dry
  /// run are configured by this one function, so they take the same path.
  nlopt::opt MakeOpt(const NloptStage& st) {
    const Stage& stage = *st.stage;
    const unsigned n = static_cast<unsigned>(p_.space.size());
    nlopt::opt opt(NloptAlgorithm(stage.algorithm), n);
    opt.set_lower_bounds(std::vector<double>(n, 0.0));
    opt.set_upper_bounds(std::vector<double>(n, 1.0));
    opt.set_maxeval(static_cast<int>(st.maxeval));
    if (st.native) {
      for (ConstraintContext& c : cctx_) opt.add_inequality_constraint(&TuningRun::ConstraintTrampoline, &c, 1e-9);
    }
    if (!IsGlobal(stage.algorithm)) {
      opt.set_xtol_abs(1e-7);
      opt.set_initial_step(stage.from_best ? 0.05 : 0.1);
    }
    return opt;
  }

  /// The dry run's view of request `position` of the stage: what the real run
  /// was answered there, or what it would be answered without simulating.
  DryAnswer Oracle(const NloptStage& st, size_t position, const std::vector<double>& x) const {
    if (position < st.xs.size()) {
      if (x != st.xs[position]) return {std::nullopt, true};
      return {st.values[position], false};
    }
    const Candidate c = Resolve(x.data());
    if (!c.feasible) return {MakeRecord(c, nullptr, st.stage->name, st.native).search_value, false};
    const auto it = prefetched_.find(x);
    if (it == prefetched_.end()) return {};
    return {SearchValue(c, it->second.outcome, st.native), false};
  }

  /// Called when the real run asks for x and nothing has it: finds the points
  /// the run will ask for next and simulates them with x. False when x is to
  /// be simulated alone.
  bool Lookahead(const std::vector<double>& x) {
    NloptStage& st = *nlopt_stage_;
    SettleSpeculation(st);
    // Nothing past the stage's end (every stage ends within max_evals): the
    // real run could not ask for it.
    const size_t room = static_cast<size_t>(std::max(0L, st.stage->end - done_));
    const size_t want = std::min(st.depth.Next(st.xs.size()), room);
    if (want < 2) return false;
    const DryOracle oracle = [&](size_t position, const std::vector<double>& y) { return Oracle(st, position, y); };
    const std::optional<unsigned> seed =
        IsStochastic(st.stage->algorithm) ? std::optional<unsigned>(p_.seed + st.index) : std::nullopt;
    std::vector<std::vector<double>> misses = DryRun(MakeOpt(st), st.x0, oracle, want, st.worst, seed);
    if (misses.empty() || misses.front() != x) return false;
    std::vector<std::vector<double>> unique;
    for (std::vector<double>& m : misses) {
      if (std::find(unique.begin(), unique.end(), m) == unique.end()) unique.push_back(std::move(m));
    }
    Prefetch(unique);
    st.speculated = std::move(unique);
    st.used = 0;
    return true;
  }

  /// Tells the depth how the last lookahead fared and drops the points the
  /// real run did not take (the guesses led elsewhere).
  void SettleSpeculation(NloptStage& st) {
    if (st.speculated.empty()) return;
    st.depth.Report(st.speculated.size(), st.used);
    for (const std::vector<double>& y : st.speculated) prefetched_.erase(y);
    st.speculated.clear();
  }

  void EndNloptStage() {
    if (nlopt_stage_) {
      for (const std::vector<double>& y : nlopt_stage_->speculated) prefetched_.erase(y);
    }
    nlopt_stage_ = nullptr;
  }

  /// Several local optimisers from distinct start points, stepped in lockstep:
  /// each round takes every running optimiser's next point, in optimiser
  /// order, and simulates the round as one batch. The points and their order
  /// depend only on the values, so one thread and many give the same
  /// evaluations; the batch is what uses the threads, which a single local
  /// method (each point depending on the last value) cannot. Every optimiser
  /// may use the whole stage budget: while all run they share it evenly, and
  /// when one converges the others go on with what it left.
  StopCause RunLockstep(const Stage& stage, std::vector<std::vector<double>> starts) {
    const bool native = SupportsInequalityConstraints(stage.algorithm) && !p_.space.constraints().empty();
    const NloptStage st{&stage, 0, stage.end - done_, native, {}, LookaheadDepth(1), {}, {}, 1.0, {}, 0};
    std::vector<std::unique_ptr<LockstepOptimizer>> runs;
    for (std::vector<double>& x0 : starts) runs.push_back(std::make_unique<LockstepOptimizer>(MakeOpt(st), std::move(x0)));
    const unsigned n = static_cast<unsigned>(p_.space.size());
    stop_ = StopCause::kNone;
    StopCause cause = StopCause::kNone;
    std::vector<std::vector<double>> round;
    while (cause == StopCause::kNone) {
      std::vector<size_t> asking;
      round.clear();
      for (size_t k = 0; k < runs.size(); ++k) {
        if (std::optional<std::vector<double>> x = runs[k]->Request()) {
          asking.push_back(k);
          round.push_back(std::move(*x));
        }
      }
      if (round.empty()) break;
      // Simulate together what will be simulated: not the replayed points,
      // nothing past the budget.
      const size_t replayed = control_.prior.size() - std::min(control_.prior.size(), replay_next_);
      const size_t room = static_cast<size_t>(std::max(0L, p_.max_evals - done_));
      const size_t last = std::min(round.size(), room);
      if (replayed < last) Prefetch({round.begin() + static_cast<long>(replayed), round.begin() + static_cast<long>(last)});
      for (size_t i = 0; i < round.size(); ++i) {
        try {
          runs[asking[i]]->Answer(Objective(n, round[i].data(), stage.name, native));
        } catch (const nlopt::forced_stop&) {
          cause = stop_ == StopCause::kNone ? StopCause::kBudget : stop_;
          break;
        }
      }
    }
    for (const std::vector<double>& y : round) prefetched_.erase(y);  // a stop left them unasked
    if (cause != StopCause::kNone) return cause;  // the optimisers are stopped when `runs` goes
    // Every optimiser has ended on its own: their outcomes are settled.
    bool all_converged = true;
    for (std::unique_ptr<LockstepOptimizer>& r : runs) {
      if (r->error()) {
        try {
          std::rethrow_exception(r->error());
        } catch (const std::exception& e) {
          throw std::runtime_error(std::string("NLopt ") + AlgorithmName(stage.algorithm) + ": " + e.what());
        }
      }
      all_converged = all_converged && r->converged();
    }
    converged_ = all_converged;
    return done_ >= p_.max_evals ? StopCause::kBudget : StopCause::kNone;
  }

  /// Up to `k` start points for a lockstep refinement: the best point so far
  /// (as StartPoint), then the next best ones that lie at least
  /// kStartSeparation from every one taken (in the unit box, largest
  /// coordinate difference), so their first trust regions do not overlap.
  std::vector<std::vector<double>> StartPoints(size_t k) const {
    constexpr double kStartSeparation = 0.1;  // twice a refinement's initial step
    std::vector<std::vector<double>> starts;
    for (const Ranked& r : ranked_) {
      if (starts.size() >= k) break;
      std::vector<double> x = p_.space.ToUnit(WithBase(r.params));
      const bool apart = std::all_of(starts.begin(), starts.end(), [&](const std::vector<double>& y) {
        double d = 0.0;
        for (size_t i = 0; i < x.size(); ++i) d = std::max(d, std::abs(x[i] - y[i]));
        return d >= kStartSeparation;
      });
      if (apart) starts.push_back(std::move(x));
    }
    return starts;
  }

  /// Keeps the kRanked best feasible points (the defaults included), by
  /// objective, earlier first on ties and the defaults after every evaluation
  /// that ties them (as StartPoint), for StartPoints.
  void Rank(double objective, long index, const ParamMap& params) {
    constexpr size_t kRanked = 64;
    if (p_.local_starts < 2 || !std::isfinite(objective)) return;
    const auto before = [](const Ranked& a, const Ranked& b) {
      return a.objective < b.objective || (a.objective == b.objective && a.index < b.index);
    };
    Ranked r{objective, index, params};
    ranked_.insert(std::upper_bound(ranked_.begin(), ranked_.end(), r, before), std::move(r));
    if (ranked_.size() > kRanked) ranked_.pop_back();
  }

  /// A refinement starts from the best point so far, or from the defaults
  /// when the baseline beat every evaluation (the result is then never worse).
  std::vector<double> StartPoint(const Stage& stage) const {
    const bool best_beats_defaults = result_.best && result_.best->objective <= result_.baseline.objective;
    return p_.space.ToUnit(stage.from_best && best_beats_defaults ? WithBase(result_.best->params) : p_.space.base());
  }

  StopCause RunPagmo(const Stage& stage, unsigned stage_index) {
    pagmo_stage_ = stage.name;
    PagmoStageOptions options;
    options.algorithm = stage.algorithm;
    options.dimension = p_.space.size();
    options.objectives = std::max<size_t>(1, p_.objectives);
    options.seed = p_.seed + stage_index;
    options.max_evals = p_.max_evals;
    options.start = StartPoint(stage);
    stop_ = StopCause::kNone;
    try {
      if (RunPagmoStage(options, *this)) converged_ = true;
      return done_ >= p_.max_evals ? StopCause::kBudget : StopCause::kNone;
    } catch (const nlopt::forced_stop&) {
      return stop_ == StopCause::kNone ? StopCause::kBudget : stop_;
    } catch (const std::exception& e) {
      if (stop_ == StopCause::kError) return stop_;
      throw std::runtime_error(AlgorithmName(stage.algorithm) + ": " + e.what());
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
    if (e.feasible) Rank(e.objective, e.index, e.params);
    UpdateFront(e);
  }

  /// A requested point: where it is simulated and how far it broke the constraints.
  struct Candidate {
    ParamMap requested, params;
    double violation{0.0};
    bool feasible{true};
  };
  Candidate Resolve(const double* x) const {
    Candidate c;
    c.requested = c.params = p_.space.ToParams(x);
    c.violation = p_.space.Violation(c.requested);
    c.feasible = p_.space.Project(c.params);
    return c;
  }

  bool Replayable(const EvaluationRecord& stored, const Candidate& c) const {
    return stored.params == p_.space.Searched(c.params) && stored.objectives.size() == p_.objectives;
  }

  /// The value the optimiser is given for a simulated feasible point.
  static double SearchValue(const Candidate& c, const EvaluationOutcome& out, bool native_constraints) {
    return native_constraints ? out.objective : out.objective * (1.0 + kConstraintPenalty * c.violation);
  }

  /// Everything but the index, timing and best-so-far fields.
  EvaluationRecord MakeRecord(const Candidate& c, const EvaluationOutcome* out, const std::string& stage,
                              bool native_constraints) const {
    EvaluationRecord e;
    e.stage = stage;
    e.params = p_.space.Searched(c.params);
    if (c.violation > 0.0) e.requested = p_.space.Searched(c.requested);
    e.feasible = c.feasible;
    if (c.feasible) {
      e.objective = out->objective;
      e.objectives = out->objectives;
      e.diverged = out->diverged;
      e.scenarios = out->scenarios;
      e.search_value = SearchValue(c, *out, native_constraints);
    } else {
      e.objective = e.search_value = 2.0 * kDivergencePenalty * (1.0 + c.violation);
      e.objectives.assign(p_.objectives, e.objective);
    }
    return e;
  }

  /// What pagmo is given: the search value, or each objective with the same
  /// constraint penalty factor.
  std::vector<double> SearchVector(const EvaluationRecord& e) const {
    if (p_.objectives == 0) return {e.search_value};
    if (!e.feasible) return e.objectives;
    const double factor = e.requested.empty() ? 1.0 : 1.0 + kConstraintPenalty * p_.space.Violation(WithBase(e.requested));
    std::vector<double> v = e.objectives;
    for (double& o : v) o *= factor;
    return v;
  }

  /// The record of the point the optimiser asks for next: replayed from the
  /// store, taken from a prefetched batch, or simulated now.
  EvaluationRecord Next(const double* x, const std::string& stage, bool native_constraints) {
    const Candidate c = Resolve(x);
    if (replay_next_ < control_.prior.size()) {
      const EvaluationRecord& stored = control_.prior[replay_next_];
      if (!Replayable(stored, c)) Stop(StopCause::kReplayMismatch);
      ++replay_next_;
      CountPrior(stored);
      return stored;
    }

    const auto t0 = Clock::now();
    EvaluationRecord e;
    if (c.feasible) {
      std::optional<EvaluationOutcome> out;
      double seconds = 0.0;
      const std::vector<double> key(x, x + p_.space.size());
      auto it = prefetched_.find(key);
      if (it == prefetched_.end() && nlopt_stage_ && Lookahead(key)) it = prefetched_.find(key);
      if (it != prefetched_.end()) {
        if (nlopt_stage_ &&
            std::find(nlopt_stage_->speculated.begin(), nlopt_stage_->speculated.end(), key) !=
                nlopt_stage_->speculated.end())
          ++nlopt_stage_->used;
        out = std::move(it->second.outcome);
        seconds = it->second.seconds;
        prefetched_.erase(it);
      } else {
        out = objective_.Evaluate(c.params, p_.keep_runs == KeepRuns::kAll, cancel_);
        if (!out) Stop(StopCause::kCancel);  // cut short: not counted, not stored
        seconds = Seconds(t0);
      }
      e = MakeRecord(c, &*out, stage, native_constraints);
      e.seconds = seconds;
    } else {
      e = MakeRecord(c, nullptr, stage, native_constraints);
      e.seconds = Seconds(t0);
    }
    e.index = done_;
    ++done_;
    ++fresh_;
    const bool improved = e.feasible && (!result_.best || e.objective < result_.best->objective);
    e.best_index = improved ? e.index : (result_.best ? result_.best->index : -1);
    e.best_objective = improved ? e.objective : (result_.best ? result_.best->objective : e.objective);
    if (improved) result_.best = e;
    if (e.feasible) Rank(e.objective, e.index, e.params);
    UpdateFront(e);
    if (control_.sink) control_.sink->OnEvaluation(e, Progress(stage));
    if (improved) {
      for (ScenarioOutcome& s : result_.best->scenarios) s.record = Record{};  // metrics only in memory
    }
    return e;
  }

  /// Keeps the non-dominated feasible evaluations of a multi-objective job, in index order.
  void UpdateFront(const EvaluationRecord& e) {
    if (p_.objectives == 0 || !e.feasible || e.diverged || e.objectives.size() != p_.objectives) return;
    for (const ParetoPoint& q : front_) {
      if (q.objectives == e.objectives || pagmo::pareto_dominance(q.objectives, e.objectives)) return;
    }
    std::erase_if(front_, [&](const ParetoPoint& q) { return pagmo::pareto_dominance(e.objectives, q.objectives); });
    front_.push_back({e.index, e.params, e.objectives});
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
    for (ParetoPoint& q : front_) {
      for (const auto& [k, v] : p_.fixed) q.params[k] = v;
    }
    result_.pareto = std::move(front_);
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
  struct Prefetched {
    EvaluationOutcome outcome;
    double seconds;  ///< the batch's wall time per candidate
  };
  std::map<std::vector<double>, Prefetched> prefetched_;  ///< by unit-cube point
  std::string pagmo_stage_;
  std::vector<ParetoPoint> front_;
  std::vector<ConstraintContext> cctx_;  ///< one per constraint, for every optimiser of the job
  NloptStage* nlopt_stage_{nullptr};     ///< the NLopt stage running now
  struct Ranked {
    double objective;
    long index;  ///< the defaults: after every evaluation
    ParamMap params;
  };
  std::vector<Ranked> ranked_;  ///< Rank's best points, best first
};

}  // namespace

ResolvedTuning ResolveTuning(TuningSpec spec) {
  ValidateTuningSpec(spec);
  // Start point and bounds from the defaults derived for the first scenario's vessel and reference
  // (an ensemble's base when the spec has ensembles only).
  const ControllerInfo& info = FindController(spec.controller);
  const Scenario& first = spec.scenarios.empty() ? spec.ensembles.front().base : spec.scenarios.front();
  TuningProblem problem{BuildSearchSpace(spec, info.schema_for(GainContextFor(first)), info.ratio_rules),
                        spec.algorithm,
                        spec.local_refine,
                        spec.max_evals,
                        spec.max_seconds,
                        spec.seed,
                        spec.keep_runs,
                        spec.fixed,
                        spec.objectives.size(),
                        spec.threads,
                        spec.local_starts};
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
