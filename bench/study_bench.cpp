// Wall time of the paper's study as `vesseltune reproduce` runs it: eight 300 s
// runs (paper-case1/2 x tlc, backstepping, adsmc, pid), metrics only, on all
// hardware threads and on one. Run:
//   ./build/bench/study_bench --benchmark_filter=Reproduce
#include <benchmark/benchmark.h>

#include "server/study/reproduction.h"

namespace {

void BM_Reproduce(benchmark::State& state) {
  const std::vector<vt::StudyJob> jobs = vt::ReproductionJobs();
  vt::SimOptions options;
  options.record = false;
  for (auto _ : state) {
    std::vector<vt::StudyRun> runs = vt::RunStudy(jobs, options, static_cast<unsigned>(state.range(0)));
    benchmark::DoNotOptimize(runs.front().result.metrics.itae);
  }
}
// 0 = one worker per hardware thread (what the command uses), 1 = sequential.
BENCHMARK(BM_Reproduce)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
