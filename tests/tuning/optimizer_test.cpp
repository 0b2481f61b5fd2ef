// The optimisers behind the ask/tell interface, driven directly: what they
// ask for, that telling them the values is all it takes to converge, and
// that one left waiting mid-request ends cleanly.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "test_objectives.h"
#include "tuning/candidate.h"
#include "tuning/nlopt_optimizer.h"
#include "tuning/pagmo_optimizer.h"

namespace vt {
namespace {

/// A board that knows nothing ahead and replays nothing.
class EmptyBoard final : public PointBoard {
 public:
  explicit EmptyBoard(long budget) : budget_(budget) {}
  std::optional<double> KnownValue(const Point&, bool) const override { return std::nullopt; }
  std::optional<std::vector<double>> KnownVector(const Point&, size_t) const override { return std::nullopt; }
  size_t Replaying() const override { return 0; }
  long Done() const override { return done; }
  long Remaining() const override { return budget_ - done; }
  void Forget(std::span<const Point>) override {}
  long done{0};

 private:
  long budget_;
};

/// Evaluates the bowl at unit-cube points and keeps the lowest value.
struct BowlTeller {
  const SearchSpace space = testing::BowlSpace();
  testing::BowlObjective bowl;
  double best{1e300};
  Told At(const Point& x) {
    const std::atomic<bool> no{false};
    Told t;
    t.record.search_value = bowl.Evaluate(space.ToParams(x.data()), false, no)->objective;
    best = std::min(best, t.record.search_value);
    return t;
  }
};

TEST(Optimizer, NloptIsAskedOnePointAtATimeAndConvergesOnTheBowl) {
  BowlTeller teller;
  EmptyBoard board(400);
  NloptOptimizer opt(teller.space, {.settings = {.algorithm = Algorithm::kBobyqa, .maxeval = 400},
                                    .x0 = teller.space.ToUnit(teller.space.base()),
                                    .seed = std::nullopt,
                                    .end = 400});
  while (std::optional<Batch> batch = opt.Ask(board)) {
    ASSERT_EQ(batch->points.size(), 1u);
    EXPECT_TRUE(batch->ahead.empty());  // one thread: no lookahead
    const Told t = teller.At(batch->points.front());
    opt.Tell({&t, 1});
    ++board.done;
  }
  EXPECT_TRUE(opt.Converged());
  EXPECT_LT(board.done, 400);
  EXPECT_LT(teller.best, 1e-8);
}

TEST(Optimizer, NloptLeftWaitingForAValueEndsCleanly) {
  BowlTeller teller;
  EmptyBoard board(50);
  auto opt = std::make_unique<NloptOptimizer>(
      teller.space, NloptOptimizerOptions{.settings = {.algorithm = Algorithm::kCrs2Lm, .maxeval = 50},
                                          .x0 = teller.space.ToUnit(teller.space.base()),
                                          .seed = 3u,
                                          .end = 50});
  ASSERT_TRUE(opt->Ask(board));
  opt.reset();  // its thread is blocked in NLopt's objective: stopped, joined, nothing thrown out
  SUCCEED();
}

TEST(Optimizer, PagmoAsksForTheWholeFirstGenerationThenForGenerations) {
  BowlTeller teller;
  const CandidateRecords records(teller.space, 0);
  const long budget = 64;
  EmptyBoard board(budget);
  const Point start = teller.space.ToUnit(teller.space.base());
  PagmoOptimizer opt({.algorithm = Algorithm::kPagmoCmaes,
                      .dimension = 3,
                      .objectives = 1,
                      .seed = 5,
                      .max_evals = budget,
                      .start = start,
                      .threads = 2},
                     records);
  std::optional<Batch> first = opt.Ask(board);
  ASSERT_TRUE(first);
  const size_t population = PagmoPopulationSize(Algorithm::kPagmoCmaes, budget);
  ASSERT_EQ(first->points.size(), population);
  EXPECT_EQ(first->points.front(), start);  // the defaults lead the first generation
  EXPECT_EQ(first->ahead, first->points);   // nothing known: all simulated together
  long asked = 0;
  for (std::optional<Batch> batch = std::move(first); batch && board.Remaining() > 0; batch = opt.Ask(board)) {
    // This board keeps nothing, so every point asked for is the first unknown
    // one of its dry pass, and is simulated ahead with the other unknown ones.
    for (size_t i = 0; i < batch->points.size(); ++i) {
      EXPECT_NE(std::find(batch->ahead.begin(), batch->ahead.end(), batch->points[i]), batch->ahead.end());
    }
    std::vector<Told> told;
    for (const Point& x : batch->points) {
      if (board.Remaining() == 0) break;
      told.push_back(teller.At(x));
      ++board.done;
    }
    asked += static_cast<long>(batch->points.size());
    if (told.size() == batch->points.size()) opt.Tell(told);
  }
  EXPECT_GE(asked, budget);
  EXPECT_LT(teller.best, teller.At(start).record.search_value);  // the generations improved on the defaults
}

}  // namespace
}  // namespace vt
