// Tuning throughput: evaluations per second of the two-case objective
// (paper-case1 + paper-case2, 300 s each, metrics only) per controller, with
// the scenarios of a candidate on 1 or 2 threads. Run:
//   ./build/bench/tuning_bench --benchmark_filter=TwoCaseObjective
// A 1,000-evaluation job takes about 1000 / evals_per_s seconds plus the
// optimiser's own time (negligible next to a simulation).
//
// TuneJob/<algorithm>/<two|one>/<evaluations>: a whole tlc job (seed 1) per
// algorithm on paper-case1+2 ("two") or paper-case1 alone ("one"), run once
// on 1 thread and once on 2; one row gives both. Counters:
//   evals_per_s_1t, evals_per_s_2t, wall_ratio: evaluations (+ the baseline)
//     per second of wall time, and 2 threads over 1 (needs two free cores);
//   sched_speedup: the wall ratio two free cores would give, from CPU times,
//     so it holds on a loaded machine: every task's thread CPU time is
//     measured (LocalEvaluator's observer), each batch of the 2-thread job is
//     laid on 2 threads in the order the pool takes its tasks (each to the
//     first free thread), and its non-simulation CPU (optimiser, dry runs) is
//     added as serial. The 1-thread job is priced with the same task times
//     (its simulation count x the 2-thread job's mean CPU per simulation,
//     plus its own non-simulation CPU), since CPU times taken minutes apart
//     on a loaded machine differ by 10-20 %;
//     Tasks are handed out longest predicted first (LocalEvaluator's
//     TaskCostModel), so that order is the one modelled;
//   lpt_speedup: the same with each batch's tasks taken longest first, as if
//     their costs were known in advance (what cost-ordered scheduling could
//     give at most);
//   cost_rank_corr: Spearman's rank correlation of the predicted and the
//     measured task costs, averaged over the 2-thread job's batches of 3 or
//     more tasks that had a prediction (1: the order was exactly right);
//   cpu_bound_speedup: process CPU over the busiest thread's (2-thread job),
//     an upper bound that ignores when the work happens (looser);
//   sims_1t, sims_2t: simulations each job ran (the second's extra are the
//     guessed points NLopt's lookahead simulated in vain);
//   cpu_1t_s, cpu_2t_s: the two jobs' process CPU;
//   sim_cpu_1t_s, sim_cpu_2t_s: the part of it spent in simulations (the
//     rest is the optimiser, the lookahead's dry runs and the pool);
//   same_result: 1 when both jobs found the same best, bit for bit.
// 48 evaluations is a quick check (for auto that is DIRECT's first
// trisection only: no local stage, every point independent of the others);
// 500 is a real job's budget (auto: 350 DIRECT + 150 BOBYQA; pagmo P = 22).
// auto_local_starts2: auto with "local_starts": 2 (two BOBYQA runs in lockstep).
// Run: ./build/bench/tuning_bench --benchmark_filter=TuneJob
#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <functional>

#include "engine/controller_registry.h"
#include "tuning/objective.h"
#include "tuning/task_evaluator.h"
#include "tuning/tuner.h"

namespace {

void BM_TwoCaseObjective(benchmark::State& state, const std::string& controller) {
  const int threads = static_cast<int>(state.range(0));
  vt::SimulationObjective objective(controller, {vt::FindScenario("paper-case1"), vt::FindScenario("paper-case2")},
                                    vt::ObjectiveSpec{}, threads);
  const vt::ParamMap params = vt::ParamValues::Resolve(vt::FindController(controller).schema, {}).values();
  const std::atomic<bool> no_cancel{false};
  for (auto _ : state) {
    auto out = objective.Evaluate(params, false, no_cancel);
    benchmark::DoNotOptimize(out);
  }
  state.counters["evals_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

double CpuSeconds(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// Lays each batch's tasks on `threads` threads in task order, each to the
/// first free one (what ThreadPool does), and sums the batches' spans.
class ScheduleModel final : public vt::BatchObserver {
 public:
  explicit ScheduleModel(int threads) : free_at_(static_cast<size_t>(threads)) {}
  void OnBatch(const std::vector<double>& cpu, const std::vector<double>& predicted) override {
    for (double c : cpu) task_cpu += c;
    tasks += static_cast<long>(cpu.size());
    span += Span(cpu);
    std::vector<double> longest_first(cpu);
    std::sort(longest_first.begin(), longest_first.end(), std::greater<>());
    span_lpt += Span(longest_first);
    if (cpu.size() >= 3 && *std::max_element(predicted.begin(), predicted.end()) > 0.0) {
      rank_correlation_sum += RankCorrelation(cpu, predicted);
      ++ranked_batches;
    }
  }
  double span{0.0}, span_lpt{0.0}, task_cpu{0.0}, rank_correlation_sum{0.0};
  long tasks{0}, ranked_batches{0};

 private:
  /// Spearman's rho of two equally long series (ties ranked by position).
  static double RankCorrelation(const std::vector<double>& a, const std::vector<double>& b) {
    const auto ranks = [](const std::vector<double>& v) {
      std::vector<size_t> order(v.size());
      for (size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) { return v[x] < v[y]; });
      std::vector<double> r(v.size());
      for (size_t i = 0; i < order.size(); ++i) r[order[i]] = static_cast<double>(i);
      return r;
    };
    const std::vector<double> ra = ranks(a), rb = ranks(b);
    const double n = static_cast<double>(a.size());
    double d2 = 0.0;
    for (size_t i = 0; i < ra.size(); ++i) d2 += (ra[i] - rb[i]) * (ra[i] - rb[i]);
    return 1.0 - 6.0 * d2 / (n * (n * n - 1.0));
  }
  double Span(const std::vector<double>& cpu) {
    std::fill(free_at_.begin(), free_at_.end(), 0.0);
    for (double c : cpu) *std::min_element(free_at_.begin(), free_at_.end()) += c;
    return *std::max_element(free_at_.begin(), free_at_.end());
  }
  std::vector<double> free_at_;
};

struct JobFigures {
  long evaluations{0}, tasks{0};
  double task_cpu{0.0}, cost_rank_correlation{0.0};
  double wall{0.0}, process_cpu{0.0}, main_cpu{0.0}, modelled_wall{0.0}, modelled_wall_lpt{0.0}, best{0.0};
};

JobFigures RunJob(vt::TuningSpec spec, int threads) {
  spec.threads = threads;
  vt::LocalEvaluator evaluator(spec.controller, vt::JobScenarios(spec), spec.objective, threads);
  ScheduleModel model(threads);
  evaluator.set_observer(&model);
  vt::TuneControl control;
  control.evaluator = &evaluator;
  JobFigures f;
  const double p0 = CpuSeconds(CLOCK_PROCESS_CPUTIME_ID), m0 = CpuSeconds(CLOCK_THREAD_CPUTIME_ID);
  const auto w0 = std::chrono::steady_clock::now();
  const vt::TuningResult r = vt::RunTuning(spec, control);
  f.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  f.process_cpu = CpuSeconds(CLOCK_PROCESS_CPUTIME_ID) - p0;
  f.main_cpu = CpuSeconds(CLOCK_THREAD_CPUTIME_ID) - m0;
  f.evaluations = r.evaluations + 1;  // the baseline too
  f.best = r.best ? r.best->objective : 0.0;
  f.tasks = model.tasks;
  f.task_cpu = model.task_cpu;
  if (model.ranked_batches > 0) f.cost_rank_correlation = model.rank_correlation_sum / model.ranked_batches;
  // What is not a simulation runs on the job's thread alone.
  const double serial = std::max(0.0, f.process_cpu - model.task_cpu);
  f.modelled_wall = model.span + serial;
  f.modelled_wall_lpt = model.span_lpt + serial;
  return f;
}

void BM_TuneJob(benchmark::State& state, vt::Algorithm algorithm, bool two_cases, long evaluations,
                int local_starts) {
  vt::TuningSpec spec;
  spec.controller = "tlc";
  spec.scenarios = {vt::FindScenario("paper-case1")};
  if (two_cases) spec.scenarios.push_back(vt::FindScenario("paper-case2"));
  spec.algorithm = algorithm;
  spec.max_evals = evaluations;
  spec.local_starts = local_starts;
  spec.keep_runs = vt::KeepRuns::kNone;
  JobFigures one, two;
  for (auto _ : state) {
    one = RunJob(spec, 1);
    two = RunJob(spec, 2);
  }
  const double rate1 = static_cast<double>(one.evaluations) / one.wall;
  const double rate2 = static_cast<double>(two.evaluations) / two.wall;
  state.counters["evals_per_s_1t"] = rate1;
  state.counters["evals_per_s_2t"] = rate2;
  state.counters["wall_ratio"] = rate2 / rate1;
  // The 1-thread job's work priced with the 2-thread job's own task CPU
  // times (both jobs' times from one run would differ by the machine's load):
  // its simulations at the 2-thread job's mean cost per simulation, plus its
  // non-simulation CPU.
  const double one_priced = two.task_cpu * static_cast<double>(one.tasks) / static_cast<double>(two.tasks) +
                            std::max(0.0, one.process_cpu - one.task_cpu);
  state.counters["sched_speedup"] = one_priced / two.modelled_wall;
  state.counters["lpt_speedup"] = one_priced / two.modelled_wall_lpt;
  // The job's CPU over its busiest thread's (the main thread, or the worker, which does the rest).
  const double busiest = std::max(two.main_cpu, two.process_cpu - two.main_cpu);
  state.counters["cpu_bound_speedup"] = busiest > 0.0 ? two.process_cpu / busiest : 1.0;
  state.counters["sims_1t"] = static_cast<double>(one.tasks);
  state.counters["sims_2t"] = static_cast<double>(two.tasks);
  state.counters["cost_rank_corr"] = two.cost_rank_correlation;
  state.counters["cpu_1t_s"] = one.process_cpu;
  state.counters["cpu_2t_s"] = two.process_cpu;
  state.counters["sim_cpu_1t_s"] = one.task_cpu;
  state.counters["sim_cpu_2t_s"] = two.task_cpu;
  state.counters["same_result"] = one.best == two.best && one.evaluations == two.evaluations ? 1.0 : 0.0;
}

int Register() {
  for (long evaluations : {48L, 500L}) {
    for (vt::Algorithm a : {vt::Algorithm::kAuto, vt::Algorithm::kPagmoCmaes, vt::Algorithm::kPagmoXnes,
                            vt::Algorithm::kPagmoSade, vt::Algorithm::kPagmoPso}) {
      for (int starts : {1, 2}) {
        if (starts > 1 && a != vt::Algorithm::kAuto) continue;
        const std::string algorithm = vt::AlgorithmName(a) + (starts > 1 ? "_local_starts2" : "");
        for (bool two : {true, false}) {
          const std::string name = "TuneJob/" + algorithm + (two ? "/two/" : "/one/") + std::to_string(evaluations);
          benchmark::RegisterBenchmark(name.c_str(), [a, two, evaluations, starts](benchmark::State& st) {
            BM_TuneJob(st, a, two, evaluations, starts);
          })->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
        }
      }
    }
  }
  for (const char* name : {"tlc", "pid", "backstepping", "adsmc"}) {
    benchmark::RegisterBenchmark((std::string("TwoCaseObjective/") + name).c_str(),
                                 [n = std::string(name)](benchmark::State& st) { BM_TwoCaseObjective(st, n); })
        ->Arg(1)
        ->Arg(2)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  return 0;
}
const int kRegistered = Register();

}  // namespace
BENCHMARK_MAIN();
