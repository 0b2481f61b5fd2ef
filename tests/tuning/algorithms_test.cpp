// Each listed algorithm finds a known minimum inside its budget.
#include <gtest/gtest.h>

#include "test_objectives.h"

namespace vt {
namespace {

using testing::BowlObjective;
using testing::BowlProblem;

struct Case {
  Algorithm algorithm;
  long budget;
  double tolerance;  ///< on each parameter, in the unit box
};

class FindsKnownMinimum : public ::testing::TestWithParam<Case> {};

TEST_P(FindsKnownMinimum, WithinToleranceAndBudget) {
  const Case c = GetParam();
  BowlObjective objective;
  const TuningProblem problem = BowlProblem(c.algorithm, c.budget);
  const TuningResult r = Tune(problem, objective);
  ASSERT_TRUE(r.best.has_value());
  EXPECT_LE(r.evaluations, c.budget);
  EXPECT_EQ(objective.points.size(), static_cast<size_t>(r.evaluations) + 1);  // + the baseline
  const std::vector<double> got = problem.space.ToUnit(r.best->params);
  const std::vector<double> want = problem.space.ToUnit({{"a", 2.0}, {"b", 1.5}, {"c", 7.0}});
  for (size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], c.tolerance) << "dimension " << i;
  EXPECT_LT(r.best->objective, r.baseline.objective);
}

std::string Name(const ::testing::TestParamInfo<Case>& info) { return AlgorithmName(info.param.algorithm); }

INSTANTIATE_TEST_SUITE_P(Algorithms, FindsKnownMinimum,
                         ::testing::Values(Case{Algorithm::kDirectL, 600, 0.01}, Case{Algorithm::kCrs2Lm, 600, 0.01},
                                           Case{Algorithm::kIsres, 3000, 0.02}, Case{Algorithm::kEsch, 3000, 0.03},
                                           Case{Algorithm::kBobyqa, 200, 1e-4}, Case{Algorithm::kNelderMead, 600, 1e-3},
                                           Case{Algorithm::kSbplx, 600, 1e-3}, Case{Algorithm::kCobyla, 600, 1e-3},
                                           Case{Algorithm::kAuto, 300, 1e-3}),
                         Name);

TEST(Tuner, BudgetIsNeverExceeded) {
  for (const auto& [algorithm, name] : AlgorithmNames()) {
    if (IsMultiObjective(algorithm)) continue;  // needs objectives: pagmo_test
    BowlObjective objective;
    const TuningResult r = Tune(BowlProblem(algorithm, 37), objective);
    EXPECT_LE(r.evaluations, 37) << name;
    EXPECT_EQ(objective.points.size(), static_cast<size_t>(r.evaluations) + 1) << name;
  }
}

TEST(Tuner, AutoRunsAGlobalThenALocalStage) {
  struct StageSink : testing::RecordingSink {
    void OnStage(const std::string& stage, const std::string& algorithm, long end) override {
      stages.push_back(stage + ":" + algorithm + ":" + std::to_string(end));
    }
    std::vector<std::string> stages;
  } sink;
  BowlObjective objective;
  TuneControl control;
  control.sink = &sink;
  Tune(BowlProblem(Algorithm::kAuto, 100), objective, control);
  ASSERT_EQ(sink.stages.size(), 2u);
  EXPECT_EQ(sink.stages[0], "global:GN_DIRECT_L:70");
  EXPECT_EQ(sink.stages[1], "local:LN_BOBYQA:100");
}

}  // namespace
}  // namespace vt

namespace vt {
namespace {

TEST(Tuner, RefinementStartsFromTheDefaultsWhenTheyBeatTheGlobalStage) {
  // Defaults at the bowl's minimum: no global point can beat them.
  TuningProblem p = testing::BowlProblem(Algorithm::kAuto, 60);
  p.space = SearchSpace(p.space.dimensions(), {{"a", 2.0}, {"b", 1.5}, {"c", 7.0}}, {});
  testing::BowlObjective objective;
  const TuningResult r = Tune(p, objective);
  ASSERT_TRUE(r.best);
  EXPECT_EQ(r.baseline.objective, 0.0);
  EXPECT_EQ(r.best->objective, 0.0);
  EXPECT_EQ(r.best->stage, "local");
}

}  // namespace
}  // namespace vt
