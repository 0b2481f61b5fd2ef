// Tuning throughput: evaluations per second of the two-case objective
// (paper-case1 + paper-case2, 300 s each, metrics only) per controller, with
// the scenarios of a candidate on 1 or 2 threads. Run:
//   ./build/bench/tuning_bench --benchmark_filter=TwoCaseObjective
// A 1,000-evaluation job takes about 1000 / evals_per_s seconds plus the
// optimiser's own time (negligible next to a simulation).
//
// TuneJob: a whole tlc job (48 evaluations, seed 1) per algorithm on
// paper-case1+2 ("two") or paper-case1 alone ("one"), 1 or 2 threads: the
// job's evaluations per second, so the 2-thread / 1-thread ratio shows how
// well the algorithm keeps both cores busy. On a loaded machine the wall
// ratio says little, so cpu_bound_speedup gives the ratio free cores would
// allow: the process's CPU time over its busiest thread's (valid for 2
// threads: the main thread and one worker). Run:
//   ./build/bench/tuning_bench --benchmark_filter=TuneJob
#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>

#include "engine/controller_registry.h"
#include "tuning/objective.h"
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

void BM_TuneJob(benchmark::State& state, vt::Algorithm algorithm, bool two_cases) {
  vt::TuningSpec spec;
  spec.controller = "tlc";
  spec.scenarios = {vt::FindScenario("paper-case1")};
  if (two_cases) spec.scenarios.push_back(vt::FindScenario("paper-case2"));
  spec.algorithm = algorithm;
  spec.max_evals = 48;
  spec.threads = static_cast<int>(state.range(0));
  spec.keep_runs = vt::KeepRuns::kNone;
  long evaluations = 0;
  double process_cpu = 0.0, main_cpu = 0.0;
  for (auto _ : state) {
    const double p0 = CpuSeconds(CLOCK_PROCESS_CPUTIME_ID), m0 = CpuSeconds(CLOCK_THREAD_CPUTIME_ID);
    evaluations += vt::RunTuning(spec).evaluations + 1;  // the baseline too
    process_cpu += CpuSeconds(CLOCK_PROCESS_CPUTIME_ID) - p0;
    main_cpu += CpuSeconds(CLOCK_THREAD_CPUTIME_ID) - m0;
  }
  state.counters["evals_per_s"] = benchmark::Counter(static_cast<double>(evaluations), benchmark::Counter::kIsRate);
  // What free cores would give, independent of the machine's load: the job's
  // CPU over its busiest thread's (the main thread, or with 2 threads the
  // worker, which does the rest). 1 thread: 1; perfectly split 2 threads: 2.
  const double busiest = std::max(main_cpu, process_cpu - main_cpu);
  state.counters["process_cpu_s"] = process_cpu;
  state.counters["cpu_bound_speedup"] = spec.threads == 1 || busiest <= 0.0 ? 1.0 : process_cpu / busiest;
}

int Register() {
  for (vt::Algorithm a : {vt::Algorithm::kAuto, vt::Algorithm::kPagmoCmaes, vt::Algorithm::kPagmoXnes,
                          vt::Algorithm::kPagmoSade, vt::Algorithm::kPagmoPso}) {
    for (bool two : {true, false}) {
      benchmark::RegisterBenchmark(("TuneJob/" + vt::AlgorithmName(a) + (two ? "/two" : "/one")).c_str(),
                                   [a, two](benchmark::State& st) { BM_TuneJob(st, a, two); })
          ->Arg(1)
          ->Arg(2)
          ->Iterations(1)
          ->Unit(benchmark::kSecond)
          ->UseRealTime();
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
