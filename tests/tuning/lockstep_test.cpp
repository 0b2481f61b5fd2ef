// A refinement with local_starts = 2: two local optimisers from the two best
// distinct points, stepped in lockstep so each round's points are simulated
// together. Same evaluations whatever the thread count, resumable and
// cancellable like any stage, and the budget counted exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "test_objectives.h"

namespace vt {
namespace {

using testing::BatchRecordingBowl;

TuningProblem TwoStarts(Algorithm a, long budget, int threads, std::vector<RatioConstraint> constraints = {}) {
  TuningProblem p = testing::BowlProblem(a, budget, std::move(constraints));
  p.threads = threads;
  p.local_starts = 2;
  return p;
}

struct Run {
  TuningResult result;
  testing::RecordingSink sink;
  BatchRecordingBowl objective;
};

std::unique_ptr<Run> Tune(const TuningProblem& p, TuneControl control = {}) {
  auto run = std::make_unique<Run>();
  control.sink = &run->sink;
  run->result = vt::Tune(p, run->objective, control);
  return run;
}

size_t LocalEvaluations(const Run& r) {
  return static_cast<size_t>(std::count_if(r.sink.evaluations.begin(), r.sink.evaluations.end(),
                                           [](const EvaluationRecord& e) { return e.stage == "local"; }));
}

void ExpectSameEvaluations(const std::vector<EvaluationRecord>& a, const std::vector<EvaluationRecord>& b,
                           const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].params, b[i].params) << what << " evaluation " << i;
    EXPECT_EQ(a[i].search_value, b[i].search_value) << what << " evaluation " << i;
    EXPECT_EQ(a[i].stage, b[i].stage) << what << " evaluation " << i;
  }
}

TEST(LockstepRefinement, PathsDoNotDependOnTheThreadCount) {
  const std::vector<RatioConstraint> a_over_c{{"a", "c", 1.0, true, "a/c>=1"}};
  for (bool constrained : {false, true}) {  // BOBYQA, then COBYLA with its native constraint
    const auto constraints = constrained ? a_over_c : std::vector<RatioConstraint>{};
    const auto one = Tune(TwoStarts(Algorithm::kAuto, 150, 1, constraints));
    ASSERT_GT(LocalEvaluations(*one), 20u);
    for (int threads : {2, 3}) {
      const auto many = Tune(TwoStarts(Algorithm::kAuto, 150, threads, constraints));
      const std::string what = std::to_string(threads) + " threads" + (constrained ? ", constrained" : "");
      ExpectSameEvaluations(one->sink.evaluations, many->sink.evaluations, what);
      EXPECT_EQ(one->result.best->params, many->result.best->params) << what;
      EXPECT_EQ(one->result.stop_reason, many->result.stop_reason) << what;
    }
  }
}

TEST(LockstepRefinement, SimulatesBothOptimisersPointsTogetherAndDiffersFromOneStart) {
  const auto two = Tune(TwoStarts(Algorithm::kAuto, 150, 1));
  const auto one = Tune(testing::BowlProblem(Algorithm::kAuto, 150));
  // Same global stage, then another refinement.
  const size_t global = two->sink.evaluations.size() - LocalEvaluations(*two);
  ASSERT_EQ(global, 105u);
  for (size_t i = 0; i < global; ++i) EXPECT_EQ(two->sink.evaluations[i].params, one->sink.evaluations[i].params);
  EXPECT_NE(two->sink.evaluations[global + 1].params, one->sink.evaluations[global + 1].params);
  // Even on one thread the refinement's rounds are batches of two (one per
  // optimiser) until one of them ends.
  const size_t pairs = static_cast<size_t>(std::count(two->objective.batches.begin(), two->objective.batches.end(), 2u));
  EXPECT_GE(2 * pairs, LocalEvaluations(*two) / 2);
  EXPECT_LT(two->result.best->objective, 1e-6);
}

TEST(LockstepRefinement, StoresExactlyTheBudget) {
  // 60 evaluations: 42 global, 18 local, too few for either optimiser to converge.
  for (int threads : {1, 2}) {
    const auto r = Tune(TwoStarts(Algorithm::kAuto, 60, threads));
    EXPECT_EQ(r->result.stop_reason, "budget");
    EXPECT_EQ(r->result.evaluations, 60);
    ASSERT_EQ(r->sink.evaluations.size(), 60u);
    for (size_t i = 0; i < 60; ++i) EXPECT_EQ(r->sink.evaluations[i].index, static_cast<long>(i));
    EXPECT_EQ(LocalEvaluations(*r), 18u);
    // One thread (no lookahead in the global stage): nothing simulated beyond
    // what was counted (+ the baseline), although the refinement's rounds are
    // batches and the last one meets the budget.
    if (threads == 1) EXPECT_EQ(r->objective.bowl.points.size(), 61u);
  }
}

TEST(LockstepRefinement, CancelledThenResumedJobEqualsTheUninterruptedOne) {
  const auto whole = Tune(TwoStarts(Algorithm::kAuto, 150, 2));
  const size_t n = whole->sink.evaluations.size();
  for (size_t cut : {std::size_t{110}, std::size_t{121}}) {  // inside the refinement, on both sides of a pair
    ASSERT_LT(cut, n);
    std::atomic<bool> cancel{false};
    struct CancelAt : testing::RecordingSink {
      std::atomic<bool>* flag;
      size_t at;
      void OnEvaluation(const EvaluationRecord& e, const TuningProgress& p) override {
        RecordingSink::OnEvaluation(e, p);
        if (evaluations.size() == at) *flag = true;
      }
    } first;
    first.flag = &cancel;
    first.at = cut;
    BatchRecordingBowl objective;
    TuneControl control;
    control.sink = &first;
    control.cancel = &cancel;
    const TuningResult cancelled = vt::Tune(TwoStarts(Algorithm::kAuto, 150, 2), objective, control);
    EXPECT_EQ(cancelled.status, TuningStatus::kCancelled);
    ASSERT_EQ(first.evaluations.size(), cut);
    ExpectSameEvaluations(first.evaluations,
                          {whole->sink.evaluations.begin(), whole->sink.evaluations.begin() + static_cast<long>(cut)},
                          "cancelled at " + std::to_string(cut));

    TuneControl resume;
    resume.prior = first.evaluations;
    resume.prior_baseline = first.baseline;
    const auto resumed = Tune(TwoStarts(Algorithm::kAuto, 150, 1), resume);
    EXPECT_EQ(resumed->result.replayed, static_cast<long>(cut));
    EXPECT_FALSE(resumed->result.restarted_from_best);
    EXPECT_EQ(resumed->result.evaluations, static_cast<long>(n));
    ExpectSameEvaluations(resumed->sink.evaluations,
                          {whole->sink.evaluations.begin() + static_cast<long>(cut), whole->sink.evaluations.end()},
                          "resumed at " + std::to_string(cut));
    EXPECT_EQ(resumed->result.best->params, whole->result.best->params);
    EXPECT_EQ(resumed->result.stop_reason, whole->result.stop_reason);
  }
}

}  // namespace
}  // namespace vt
