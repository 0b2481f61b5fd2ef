// compare's machinery: parallel runs equal sequential ones bit for bit, bad
// jobs are rejected before anything runs, ratios to the best are right.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "engine/config_error.h"
#include "engine/controller_registry.h"
#include "server/study/comparison.h"

namespace vt {
namespace {

std::vector<StudyJob> ShortJobs() {
  Scenario s = FindScenario("paper-case2");
  s.T = 20.0;
  std::vector<StudyJob> jobs;
  for (const char* name : {"tlc", "backstepping", "adsmc", "pid"}) jobs.push_back({s, {name, {}, {}}});
  return jobs;
}

TEST(RunStudy, ParallelRunsAreBitIdenticalToSequentialOnes) {
  const std::vector<StudyJob> jobs = ShortJobs();
  SimOptions options;
  options.record = false;
  const std::vector<StudyRun> runs = RunStudy(jobs, options, 4);
  ASSERT_EQ(runs.size(), jobs.size());
  for (size_t i = 0; i < jobs.size(); ++i) {
    EXPECT_EQ(runs[i].config.name, jobs[i].config.name) << "results come back in job order";
    auto ctl = MakeController(jobs[i].config);
    const Metrics m = Simulate(jobs[i].scenario, *ctl, options).metrics;
    EXPECT_EQ(runs[i].result.metrics.itae, m.itae) << jobs[i].config.name;
    EXPECT_EQ(runs[i].result.metrics.control_energy, m.control_energy) << jobs[i].config.name;
  }
}

TEST(RunStudy, RejectsAnUnknownControllerBeforeRunningAnything) {
  std::vector<StudyJob> jobs = ShortJobs();
  jobs.push_back({jobs.front().scenario, {"nope", {}, {}}});
  try {
    RunStudy(jobs, {});
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "controller");
  }
}

TEST(RunStudy, RejectsABadParameterNamingIt) {
  std::vector<StudyJob> jobs = ShortJobs();
  jobs[1].config.params["k1_1"] = -1.0;
  try {
    RunStudy(jobs, {});
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "params.k1_1");
  }
}

TEST(RatioToBest, DividesEachAxisByItsSmallestValue) {
  const std::vector<Axis3> r = RatioToBest(std::vector<Axis3>{{2.0, 9.0, 0.0}, {4.0, 3.0, 0.0}, {1.0, 6.0, 5.0}});
  EXPECT_DOUBLE_EQ(r[0][0], 2.0);
  EXPECT_DOUBLE_EQ(r[1][0], 4.0);
  EXPECT_DOUBLE_EQ(r[2][0], 1.0);
  EXPECT_DOUBLE_EQ(r[0][1], 3.0);
  EXPECT_DOUBLE_EQ(r[1][1], 1.0);
  EXPECT_DOUBLE_EQ(r[0][2], 1.0) << "0 / 0: equal to the best";
  EXPECT_TRUE(std::isinf(r[2][2])) << "non-zero against a zero best";
}

TEST(RatioToBest, IsNotANumberWhenAValueIsNotFinite) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> r = RatioToBest(std::vector<double>{1.0, nan});
  EXPECT_TRUE(std::isnan(r[1]));
}

TEST(ComparisonJson, HasEveryControllerWithMetricsAndRatios) {
  const std::vector<StudyRun> runs = RunStudy(ShortJobs(), {});
  const json j = ComparisonToJson(runs);
  EXPECT_EQ(j["scenario"], "paper-case2");
  ASSERT_EQ(j["order"].size(), 4u);
  for (const StudyRun& r : runs) {
    const json& c = j["controllers"][r.config.name];
    EXPECT_EQ(c["metrics"]["itae"][0].get<double>(), r.result.metrics.itae[0]);
    for (const ComparedMetric& m : ComparedMetrics()) ASSERT_EQ(c["ratio_to_best"][m.key].size(), 3u) << m.key;
  }
  double best = std::numeric_limits<double>::infinity();
  for (const StudyRun& r : runs) best = std::min(best, Sum(r.result.metrics.itae));
  for (const StudyRun& r : runs) {
    EXPECT_DOUBLE_EQ(j["controllers"][r.config.name]["ratio_to_best"]["itae_sum"].get<double>(),
                     Sum(r.result.metrics.itae) / best);
  }
}

}  // namespace
}  // namespace vt
