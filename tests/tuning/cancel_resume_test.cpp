// Cancellation stops within one evaluation; an interrupted job resumed from
// its stored evaluations finishes with evaluations = budget, each counted once,
// on the same path as an uninterrupted job.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "engine/controller_registry.h"
#include "test_objectives.h"

namespace vt {
namespace {

/// Cancels the job from the sink once `after` evaluations are stored (the
/// store-then-crash pattern of a killed job).
class CancelAfter : public testing::RecordingSink {
 public:
  CancelAfter(std::atomic<bool>& flag, size_t after) : flag_(flag), after_(after) {}
  void OnEvaluation(const EvaluationRecord& e, const TuningProgress& p) override {
    RecordingSink::OnEvaluation(e, p);
    if (evaluations.size() == after_) flag_ = true;
  }

 private:
  std::atomic<bool>& flag_;
  size_t after_;
};

TEST(Cancel, StopsBeforeTheNextEvaluation) {
  std::atomic<bool> cancel{false};
  CancelAfter sink(cancel, 5);
  testing::BowlObjective objective;
  TuneControl control;
  control.sink = &sink;
  control.cancel = &cancel;
  const TuningResult r = Tune(testing::BowlProblem(Algorithm::kCrs2Lm, 500), objective, control);
  EXPECT_EQ(r.status, TuningStatus::kCancelled);
  EXPECT_EQ(r.stop_reason, "cancelled");
  EXPECT_EQ(r.evaluations, 5);
  EXPECT_EQ(objective.points.size(), 6u);  // baseline + 5
}

/// Takes ~20 ms per evaluation and says when one starts.
class SlowObjective final : public Objective {
 public:
  std::optional<EvaluationOutcome> Evaluate(const ParamMap& p, bool keep, const std::atomic<bool>& c) override {
    started.fetch_add(1);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    return bowl.Evaluate(p, keep, c);
  }
  std::atomic<int> started{0};
  testing::BowlObjective bowl;
};

TEST(Cancel, FromAnotherThreadWithinOneEvaluation) {
  SlowObjective objective;
  std::atomic<bool> cancel{false};
  TuneControl control;
  control.cancel = &cancel;
  std::thread canceller([&] {
    while (objective.started.load() < 4) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    cancel = true;
  });
  const TuningResult r = Tune(testing::BowlProblem(Algorithm::kSbplx, 1000), objective, control);
  canceller.join();
  const int started_at_cancel = 4;  // baseline + 3 counted evaluations had started
  EXPECT_EQ(r.status, TuningStatus::kCancelled);
  // The evaluation running when the flag was set may finish; no other starts.
  EXPECT_LE(objective.started.load(), started_at_cancel + 1);
  EXPECT_LE(r.evaluations, started_at_cancel);
}

TEST(Cancel, ScenariosNotYetStartedAreSkipped) {
  SimulationObjective objective("pid", testing::ShortPaperCases(5.0), ObjectiveSpec{}, 1);
  const std::atomic<bool> cancelled{true};
  EXPECT_FALSE(objective.Evaluate(ParamValues::Resolve(FindController("pid").schema, {}).values(), false, cancelled));
}

struct ResumeCase {
  Algorithm algorithm;
  size_t interrupt_after;
};

class Resume : public ::testing::TestWithParam<ResumeCase> {};

TEST_P(Resume, FinishesTheBudgetOnTheUninterruptedPath) {
  const ResumeCase c = GetParam();
  const long budget = 60;
  const TuningProblem problem = testing::BowlProblem(c.algorithm, budget);

  testing::RecordingSink whole;
  testing::BowlObjective whole_objective;
  TuneControl whole_control;
  whole_control.sink = &whole;
  const TuningResult uninterrupted = Tune(problem, whole_objective, whole_control);
  ASSERT_EQ(uninterrupted.evaluations, budget);

  std::atomic<bool> kill{false};
  CancelAfter first(kill, c.interrupt_after);
  testing::BowlObjective first_objective;
  TuneControl first_control;
  first_control.sink = &first;
  first_control.cancel = &kill;
  const TuningResult interrupted = Tune(problem, first_objective, first_control);
  ASSERT_EQ(interrupted.status, TuningStatus::kCancelled);
  ASSERT_EQ(first.evaluations.size(), c.interrupt_after);

  testing::RecordingSink second;
  testing::BowlObjective second_objective;
  TuneControl resume;
  resume.sink = &second;
  resume.prior = first.evaluations;
  resume.prior_baseline = first.baseline;
  const TuningResult resumed = Tune(problem, second_objective, resume);

  EXPECT_EQ(resumed.evaluations, budget);
  EXPECT_EQ(resumed.replayed, static_cast<long>(c.interrupt_after));
  EXPECT_FALSE(resumed.restarted_from_best);
  EXPECT_FALSE(second.baseline.has_value());                              // not evaluated again
  EXPECT_EQ(second_objective.points.size(), budget - c.interrupt_after);  // nothing simulated twice
  ASSERT_EQ(first.evaluations.size() + second.evaluations.size(), whole.evaluations.size());
  for (size_t i = 0; i < second.evaluations.size(); ++i) {
    const EvaluationRecord& e = second.evaluations[i];
    EXPECT_EQ(e.index, static_cast<long>(c.interrupt_after + i));
    EXPECT_EQ(e.params, whole.evaluations[e.index].params);
    EXPECT_EQ(e.objective, whole.evaluations[e.index].objective);
  }
  EXPECT_EQ(resumed.best->params, uninterrupted.best->params);
}

INSTANTIATE_TEST_SUITE_P(Algorithms, Resume,
                         ::testing::Values(ResumeCase{Algorithm::kCrs2Lm, 17}, ResumeCase{Algorithm::kAuto, 45},
                                           ResumeCase{Algorithm::kNelderMead, 1}, ResumeCase{Algorithm::kIsres, 30},
                                           ResumeCase{Algorithm::kPagmoCmaes, 13}, ResumeCase{Algorithm::kPagmoSade, 20},
                                           ResumeCase{Algorithm::kPagmoPso, 8}),
                         [](const auto& info) {
                           std::string name = AlgorithmName(info.param.algorithm);
                           std::replace(name.begin(), name.end(), ':', '_');
                           return name;
                         });

TEST(Resume, RestartsFromTheBestWhenTheStoredPathCannotBeFollowed) {
  const long budget = 50;
  const TuningProblem problem = testing::BowlProblem(Algorithm::kCrs2Lm, budget);
  std::atomic<bool> kill{false};
  CancelAfter first(kill, 20);
  testing::BowlObjective objective;
  TuneControl control;
  control.sink = &first;
  control.cancel = &kill;
  Tune(problem, objective, control);

  std::vector<EvaluationRecord> stored = first.evaluations;
  stored[10].params["b"] += 1e-3;  // as if written by another code version
  testing::RecordingSink second;
  testing::BowlObjective objective2;
  TuneControl resume;
  resume.sink = &second;
  resume.prior = stored;
  resume.prior_baseline = first.baseline;
  const TuningResult r = Tune(problem, objective2, resume);
  EXPECT_TRUE(r.restarted_from_best);
  EXPECT_EQ(r.replayed, 20);
  ASSERT_FALSE(second.evaluations.empty());
  EXPECT_EQ(second.evaluations.front().index, 20);
  EXPECT_EQ(second.evaluations.front().stage, "restart");
  EXPECT_LE(r.evaluations, budget);
  EXPECT_EQ(r.evaluations, 20 + static_cast<long>(second.evaluations.size()));
}

}  // namespace
}  // namespace vt
