// Same seed, 1 thread vs 2 threads: identical evaluations and result; and two
// jobs on concurrent threads match sequential ones (NLopt's RNG is per thread).
#include <gtest/gtest.h>

#include <thread>

#include "test_objectives.h"

namespace vt {
namespace {

TuningSpec PidSpec(Algorithm algorithm, int threads) {
  TuningSpec spec;
  spec.controller = "pid";
  spec.scenarios = testing::ShortPaperCases(15.0);
  spec.parameters = {{"kp_1", 1.0, 200.0, ParamScale::kLog},
                     {"kd_1", 1.0, 200.0, ParamScale::kLog},
                     {"kp_3", 0.1, 50.0, ParamScale::kLog}};
  spec.algorithm = algorithm;
  spec.max_evals = 24;
  spec.seed = 42;
  spec.threads = threads;
  spec.keep_runs = KeepRuns::kNone;
  if (IsMultiObjective(algorithm)) spec.objectives = {{"itae"}, {"effort"}};
  return spec;
}

std::vector<double> Values(const testing::RecordingSink& sink) {
  std::vector<double> v;
  for (const EvaluationRecord& e : sink.evaluations) v.push_back(e.objective);
  return v;
}

TEST(Determinism, OneAndTwoThreadsGiveIdenticalResults) {
  for (Algorithm algorithm : {Algorithm::kCrs2Lm, Algorithm::kAuto, Algorithm::kPagmoCmaes, Algorithm::kPagmoSade,
                              Algorithm::kPagmoXnes, Algorithm::kPagmoPso, Algorithm::kPagmoNsga2,
                              Algorithm::kPagmoMoead}) {
    testing::RecordingSink one, two;
    TuneControl c1, c2;
    c1.sink = &one;
    c2.sink = &two;
    const TuningResult r1 = RunTuning(PidSpec(algorithm, 1), c1);
    const TuningResult r2 = RunTuning(PidSpec(algorithm, 2), c2);
    ASSERT_TRUE(r1.best && r2.best);
    EXPECT_EQ(r1.best->params, r2.best->params) << AlgorithmName(algorithm);
    EXPECT_EQ(r1.best->objective, r2.best->objective);
    EXPECT_EQ(r1.evaluations, r2.evaluations);
    EXPECT_EQ(Values(one), Values(two));
    ASSERT_EQ(one.evaluations.size(), two.evaluations.size());
    for (size_t i = 0; i < one.evaluations.size(); ++i) {
      EXPECT_EQ(one.evaluations[i].params, two.evaluations[i].params);
      EXPECT_EQ(one.evaluations[i].objectives, two.evaluations[i].objectives);
    }
    ASSERT_EQ(r1.pareto.size(), r2.pareto.size());
    for (size_t i = 0; i < r1.pareto.size(); ++i) EXPECT_EQ(r1.pareto[i].objectives, r2.pareto[i].objectives);
  }
}

TEST(Determinism, DifferentSeedsExploreDifferentPoints) {
  TuningSpec a = PidSpec(Algorithm::kCrs2Lm, 1), b = a;
  b.seed = 43;
  testing::RecordingSink sa, sb;
  TuneControl ca, cb;
  ca.sink = &sa;
  cb.sink = &sb;
  RunTuning(a, ca);
  RunTuning(b, cb);
  EXPECT_NE(Values(sa), Values(sb));
}

TEST(Determinism, ConcurrentStochasticJobsMatchSequentialOnes) {
  auto run = [](unsigned seed) {
    testing::BowlObjective objective;
    TuningProblem p = testing::BowlProblem(Algorithm::kEsch, 400);
    p.seed = seed;
    return Tune(p, objective).best->params;
  };
  const ParamMap seq1 = run(1), seq2 = run(2);
  ParamMap par1, par2;
  std::thread t1([&] { par1 = run(1); });
  std::thread t2([&] { par2 = run(2); });
  t1.join();
  t2.join();
  EXPECT_EQ(par1, seq1);
  EXPECT_EQ(par2, seq2);
  EXPECT_NE(seq1, seq2);
}

}  // namespace
}  // namespace vt
