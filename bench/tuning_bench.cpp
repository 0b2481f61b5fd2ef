// Tuning throughput: evaluations per second of the two-case objective
// (paper-case1 + paper-case2, 300 s each, metrics only) per controller, with
// the scenarios of a candidate on 1 or 2 threads. Run:
//   ./build/bench/tuning_bench --benchmark_filter=TwoCaseObjective
// A 1,000-evaluation job takes about 1000 / evals_per_s seconds plus the
// optimiser's own time (negligible next to a simulation).
#include <benchmark/benchmark.h>

#include "engine/controller_registry.h"
#include "tuning/objective.h"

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

int Register() {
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
