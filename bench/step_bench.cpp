// ns per simulated step (controller + plant + metrics) for each controller on
// paper-case2 at h = 0.01, over a whole 300 s run. Run:
//   ./build/bench/step_bench --benchmark_filter=Step
#include <benchmark/benchmark.h>

#include "engine/controller_registry.h"
#include "engine/simulator.h"

namespace {

void BM_Step(benchmark::State& state, const std::string& controller, bool record) {
  const vt::Scenario s = vt::FindScenario("paper-case2");
  auto ctl = vt::MakeController({controller, {}, {}});
  vt::SimOptions options;
  options.record = record;
  long steps = 0;
  for (auto _ : state) {
    vt::SimResult r = vt::Simulate(s, *ctl, options);
    steps += r.metrics.steps;
    benchmark::DoNotOptimize(r.metrics.itae);
  }
  // Seconds per step, printed with an SI prefix ("250n" = 250 ns per step).
  state.counters["per_step"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

int Register() {
  for (const vt::ControllerInfo& info : vt::Controllers()) {
    benchmark::RegisterBenchmark(("Step/" + info.name + "/metrics_only").c_str(),
                                 [name = info.name](benchmark::State& st) { BM_Step(st, name, false); })
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("Step/" + info.name + "/full_record").c_str(),
                                 [name = info.name](benchmark::State& st) { BM_Step(st, name, true); })
        ->Unit(benchmark::kMillisecond);
  }
  return 0;
}
const int kRegistered = Register();

}  // namespace

BENCHMARK_MAIN();
