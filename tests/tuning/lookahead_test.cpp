// NLopt stages simulate several points at once when the job has threads
// (tuning/nlopt_lookahead.h): the evaluations and the result stay bit for bit
// those of a one-thread job, and DIRECT's and BOBYQA's value-independent
// points really are simulated together.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <utility>
#include <vector>

#include "test_objectives.h"
#include "tuning/nlopt_lookahead.h"

namespace vt {
namespace {

using testing::BatchRecordingBowl;

struct Run {
  TuningResult result;
  testing::RecordingSink sink;
  BatchRecordingBowl objective;
};

std::unique_ptr<Run> TuneBowl(Algorithm a, long budget, int threads, std::vector<RatioConstraint> constraints = {}) {
  auto run = std::make_unique<Run>();
  TuningProblem p = testing::BowlProblem(a, budget, std::move(constraints));
  p.threads = threads;
  TuneControl control;
  control.sink = &run->sink;
  run->result = Tune(p, run->objective, control);
  return run;
}

void ExpectSamePath(const Run& a, const Run& b, const std::string& what) {
  ASSERT_TRUE(a.result.best && b.result.best) << what;
  EXPECT_EQ(a.result.best->params, b.result.best->params) << what;
  EXPECT_EQ(a.result.best->objective, b.result.best->objective) << what;
  EXPECT_EQ(a.result.evaluations, b.result.evaluations) << what;
  EXPECT_EQ(a.result.stop_reason, b.result.stop_reason) << what;
  ASSERT_EQ(a.sink.evaluations.size(), b.sink.evaluations.size()) << what;
  for (size_t i = 0; i < a.sink.evaluations.size(); ++i) {
    EXPECT_EQ(a.sink.evaluations[i].params, b.sink.evaluations[i].params) << what << " evaluation " << i;
    EXPECT_EQ(a.sink.evaluations[i].search_value, b.sink.evaluations[i].search_value) << what << " evaluation " << i;
    EXPECT_EQ(a.sink.evaluations[i].stage, b.sink.evaluations[i].stage) << what << " evaluation " << i;
  }
}

TEST(Lookahead, NloptPathsDoNotDependOnTheThreadCount) {
  for (Algorithm a : {Algorithm::kAuto, Algorithm::kDirectL, Algorithm::kBobyqa, Algorithm::kNelderMead,
                      Algorithm::kSbplx, Algorithm::kCobyla, Algorithm::kCrs2Lm, Algorithm::kIsres,
                      Algorithm::kEsch}) {
    const auto one = TuneBowl(a, 150, 1);
    for (int threads : {2, 4}) {
      const auto many = TuneBowl(a, 150, threads);
      ExpectSamePath(*one, *many, AlgorithmName(a) + " on " + std::to_string(threads) + " threads");
    }
    // One thread: nothing speculative, each point simulated once (+ the baseline).
    EXPECT_EQ(one->objective.Simulated(), static_cast<size_t>(one->result.evaluations) + 1) << AlgorithmName(a);
    EXPECT_EQ(one->objective.InBatchesOfAtLeastTwo(), 0u) << AlgorithmName(a);
  }
}

TEST(Lookahead, ConstrainedPathsDoNotDependOnTheThreadCount) {
  // The bowl's minimum violates a / c >= 1: projections, penalties and COBYLA's and ISRES's native constraints.
  const std::vector<RatioConstraint> a_over_c{{"a", "c", 1.0, true, "a/c>=1"}};
  for (Algorithm a : {Algorithm::kAuto, Algorithm::kCobyla, Algorithm::kIsres, Algorithm::kDirectL}) {
    const auto one = TuneBowl(a, 120, 1, a_over_c);
    const auto two = TuneBowl(a, 120, 2, a_over_c);
    ExpectSamePath(*one, *two, AlgorithmName(a) + " constrained");
  }
}

TEST(Lookahead, AutoSimulatesDirectAndBobyqaStartInBatches) {
  const auto two = TuneBowl(Algorithm::kAuto, 150, 2);
  const long evaluations = two->result.evaluations;
  // Most of DIRECT's points (and BOBYQA's first model) do not depend on each
  // other's values: the bulk of the job is simulated in batches.
  EXPECT_GT(two->objective.InBatchesOfAtLeastTwo(), static_cast<size_t>(evaluations) / 2);
  // What was simulated in vain (guessed points never asked for) stays a small share.
  EXPECT_LT(two->objective.Simulated(), static_cast<size_t>(evaluations) * 3 / 2);
  std::printf("auto on the bowl, 2 threads: %ld evaluations, %zu simulated, %zu in batches of 2 or more, %zu batches\n",
              evaluations, two->objective.Simulated(), two->objective.InBatchesOfAtLeastTwo(),
              two->objective.batches.size());
}

TEST(Lookahead, BobyqaSimulatesItsWholeFirstModelAsOneBatch) {
  const auto two = TuneBowl(Algorithm::kBobyqa, 150, 2);
  const size_t n = testing::BowlSpace().size();
  const auto first = std::find_if(two->objective.batches.begin(), two->objective.batches.end(),
                                  [](size_t b) { return b >= 2; });
  ASSERT_NE(first, two->objective.batches.end());
  EXPECT_EQ(*first, 2 * n + 1);  // x0 and x0 +- step along every axis, and not one point more
}

TEST(Lookahead, ResumedSpeculativeJobFollowsTheUninterruptedPath) {
  const auto whole = TuneBowl(Algorithm::kAuto, 150, 2);
  const size_t n = whole->sink.evaluations.size();  // BOBYQA converges before the budget
  ASSERT_GT(n, 115u);
  ASSERT_EQ(whole->result.evaluations, static_cast<long>(n));
  TuningProblem p = testing::BowlProblem(Algorithm::kAuto, 150);
  p.threads = 2;
  for (size_t cut : {std::size_t{7}, std::size_t{110}}) {  // inside DIRECT, inside BOBYQA
    std::vector<EvaluationRecord> stored(whole->sink.evaluations.begin(), whole->sink.evaluations.begin() + cut);
    testing::RecordingSink second;
    BatchRecordingBowl objective;
    TuneControl resume;
    resume.sink = &second;
    resume.prior = stored;
    resume.prior_baseline = whole->sink.baseline;
    const TuningResult r = Tune(p, objective, resume);
    EXPECT_EQ(r.evaluations, static_cast<long>(n));
    EXPECT_EQ(r.replayed, static_cast<long>(cut));
    EXPECT_FALSE(r.restarted_from_best);
    ASSERT_EQ(second.evaluations.size(), n - cut);
    for (size_t i = 0; i < second.evaluations.size(); ++i) {
      EXPECT_EQ(second.evaluations[i].params, whole->sink.evaluations[cut + i].params) << cut << " " << i;
      EXPECT_EQ(second.evaluations[i].objective, whole->sink.evaluations[cut + i].objective) << cut << " " << i;
    }
    EXPECT_EQ(r.best->params, whole->result.best->params);
  }
}

TEST(Lookahead, CancelledSpeculativeJobStopsAndCountsNothingUnasked) {
  std::atomic<bool> cancel{false};
  struct CancelAt : testing::RecordingSink {
    std::atomic<bool>* flag;
    void OnEvaluation(const EvaluationRecord& e, const TuningProgress& p) override {
      RecordingSink::OnEvaluation(e, p);
      if (evaluations.size() == 20) *flag = true;
    }
  } sink;
  sink.flag = &cancel;
  BatchRecordingBowl objective;
  TuningProblem p = testing::BowlProblem(Algorithm::kAuto, 150);
  p.threads = 2;
  TuneControl control;
  control.sink = &sink;
  control.cancel = &cancel;
  const TuningResult r = Tune(p, objective, control);
  EXPECT_EQ(r.status, TuningStatus::kCancelled);
  EXPECT_EQ(r.evaluations, 20);
  EXPECT_EQ(sink.evaluations.size(), 20u);
  const auto whole = TuneBowl(Algorithm::kAuto, 150, 1);
  for (size_t i = 0; i < 20; ++i) EXPECT_EQ(sink.evaluations[i].params, whole->sink.evaluations[i].params);
}

/// Lookaheads in a row: each {asked, used} is the depth the next lookahead
/// must ask for and how many of its points the real run then takes (a single
/// point, asked 1, is no guess and reports nothing).
void Walk(LookaheadDepth& d, const std::vector<std::pair<size_t, size_t>>& lookaheads) {
  for (size_t i = 0; i < lookaheads.size(); ++i) {
    ASSERT_EQ(d.Next(), lookaheads[i].first) << "lookahead " << i;
    d.Report(lookaheads[i].first, lookaheads[i].second);
  }
}

TEST(LookaheadDepth, GrowsWhileGuessesAreUsedAndBacksOffWhenNoneIs) {
  LookaheadDepth d(8);
  Walk(d, {{2, 2}, {4, 4}, {8, 8},
           {8, 3},                    // capped at 8; the iteration ended after three
           {3, 1},                    // only the asked point: one single point, then guess again
           {1, 1}, {2, 1},            // again in vain: three single points
           {1, 1}, {1, 1}, {1, 1}, {2, 2},  // a used guess ends the back-off
           {4, 1}, {1, 1}, {2, 2}});
}

TEST(LookaheadDepth, StaysAtTheDepthUsedAndProbesDeeperEverLessOften) {
  // BOBYQA's later steps: two points at a time are exact, a third never is.
  LookaheadDepth d(16);
  Walk(d, {{2, 2}, {4, 2}});  // fallback 1: one wholly used lookahead at 2 before probing
  Walk(d, {{2, 2}, {2, 2}, {4, 2}});  // fallback 2: three
  Walk(d, std::vector<std::pair<size_t, size_t>>(4, {2, 2}));
  Walk(d, {{4, 2}});  // fallback 3: seven
  Walk(d, std::vector<std::pair<size_t, size_t>>(8, {2, 2}));
  Walk(d, {{4, 4},  // deeper, wholly used: the probing starts over
           {8, 5}, {5, 5}, {5, 5}, {10, 10}});
}

TEST(LookaheadDepth, AsksForAKnownFirstBatchWholeThenStartsAtTwo) {
  LookaheadDepth d(16, 49);  // BOBYQA's first model in 24 dimensions
  EXPECT_EQ(d.Next(), 49u);
  d.Report(49, 49);
  EXPECT_EQ(d.Next(), 2u);
  d.Report(2, 2);
  EXPECT_EQ(d.Next(), 4u);
  LookaheadDepth resumed(16, 49);
  EXPECT_EQ(resumed.Next(10), 39u);  // 10 of the 49 replayed from the store
  LookaheadDepth one_thread(1, 49);
  EXPECT_EQ(one_thread.Next(), 1u);
}

TEST(LookaheadDepth, OneThreadOrFullEvaluationsNeverGuess) {
  EXPECT_EQ(MaxLookahead(1, 1), 1u);
  EXPECT_EQ(MaxLookahead(2, 1), 16u);
  EXPECT_EQ(MaxLookahead(2, 2), 8u);
  EXPECT_EQ(MaxLookahead(2, 3), 6u);
  EXPECT_EQ(MaxLookahead(2, 64), 1u);
  LookaheadDepth d(1);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(d.Next(), 1u);
    d.Report(1, 1);
  }
}

}  // namespace
}  // namespace vt
