// pagmo2 algorithms: they find a known minimum, evaluate a whole generation
// in one batch, never exceed the budget, resume by replay, and the
// multi-objective ones return a Pareto front of non-dominated evaluations.
#include <gtest/gtest.h>

#include <pagmo/utils/multi_objective.hpp>

#include "test_objectives.h"
#include "tuning/pagmo_optimizer.h"

namespace vt {
namespace {

const Algorithm kSingle[] = {Algorithm::kPagmoCmaes, Algorithm::kPagmoXnes, Algorithm::kPagmoSade,
                             Algorithm::kPagmoPso};
const Algorithm kMulti[] = {Algorithm::kPagmoNsga2, Algorithm::kPagmoMoead};

/// The bowl that also records how the tuner asked: batch sizes and single calls.
class BatchBowl final : public Objective {
 public:
  std::optional<EvaluationOutcome> Evaluate(const ParamMap& p, bool keep, const std::atomic<bool>& c) override {
    ++singles;
    return bowl.Evaluate(p, keep, c);
  }
  std::vector<std::optional<EvaluationOutcome>> EvaluateBatch(const std::vector<ParamMap>& candidates, bool keep,
                                                              const std::atomic<bool>& c) override {
    batches.push_back(candidates.size());
    std::vector<std::optional<EvaluationOutcome>> out;
    for (const ParamMap& p : candidates) out.push_back(bowl.Evaluate(p, keep, c));
    return out;
  }
  testing::BowlObjective bowl;
  std::vector<size_t> batches;
  long singles{0};
};

/// Two objectives in conflict along b: (b - 1.5)^2 and (b + 1)^2, both plus
/// the bowl's a and c terms; the front is b in [-1, 1.5] at a = 2, c = 7.
class TwoBowls final : public Objective {
 public:
  std::optional<EvaluationOutcome> Evaluate(const ParamMap& p, bool, const std::atomic<bool>&) override {
    ++count;
    const double a = p.at("a"), b = p.at("b"), c = p.at("c");
    const double rest = std::pow(std::log(a / 2.0), 2) + 0.5 * std::pow(c - 7.0, 2);
    EvaluationOutcome out;
    out.objectives = {std::pow(b - 1.5, 2) + rest, std::pow(b + 1.0, 2) + rest};
    out.objective = out.objectives[0] + out.objectives[1];
    return out;
  }
  long count{0};
};

TuningProblem MultiProblem(Algorithm a, long max_evals) {
  TuningProblem p = testing::BowlProblem(a, max_evals);
  p.objectives = 2;
  return p;
}

TEST(Pagmo, SingleObjectiveAlgorithmsFindTheBowlsMinimum) {
  // PSO converges slowest (as NLopt's ESCH does among NLopt's).
  for (Algorithm a : kSingle) {
    const bool pso = a == Algorithm::kPagmoPso;
    BatchBowl objective;
    const TuningResult r = Tune(testing::BowlProblem(a, 1500), objective);
    ASSERT_TRUE(r.best) << AlgorithmName(a);
    EXPECT_EQ(r.evaluations, 1500) << AlgorithmName(a);
    EXPECT_LT(r.best->objective, pso ? 2e-2 : 1e-3) << AlgorithmName(a);
    EXPECT_NEAR(r.best->params.at("b"), 1.5, pso ? 0.15 : 0.05) << AlgorithmName(a);
  }
}

TEST(Pagmo, EachGenerationIsOneBatch) {
  for (Algorithm a : kSingle) {
    BatchBowl objective;
    const long budget = 200;
    const size_t population = PagmoPopulationSize(a, budget);
    Tune(testing::BowlProblem(a, budget), objective);
    ASSERT_FALSE(objective.batches.empty());
    EXPECT_EQ(objective.batches.front(), population) << AlgorithmName(a);
    EXPECT_EQ(objective.singles, 1) << AlgorithmName(a);  // the baseline only
    size_t total = 0;
    for (size_t b : objective.batches) total += b;
    EXPECT_EQ(total, static_cast<size_t>(budget)) << AlgorithmName(a);  // nothing simulated in vain
  }
}

TEST(Pagmo, PopulationSizeFollowsTheBudget) {
  EXPECT_EQ(PagmoPopulationSize(Algorithm::kPagmoCmaes, 10), 8u);
  EXPECT_EQ(PagmoPopulationSize(Algorithm::kPagmoCmaes, 500), 22u);
  EXPECT_EQ(PagmoPopulationSize(Algorithm::kPagmoNsga2, 500), 24u);
  EXPECT_EQ(PagmoPopulationSize(Algorithm::kPagmoSade, 1'000'000), 64u);
}

TEST(Pagmo, BudgetIsNeverExceeded) {
  for (Algorithm a : kSingle) {
    testing::BowlObjective objective;
    const TuningResult r = Tune(testing::BowlProblem(a, 37), objective);
    EXPECT_EQ(r.evaluations, 37) << AlgorithmName(a);
    EXPECT_EQ(objective.points.size(), 38u) << AlgorithmName(a);
  }
  for (Algorithm a : kMulti) {
    TwoBowls objective;
    const TuningResult r = Tune(MultiProblem(a, 37), objective);
    EXPECT_EQ(r.evaluations, 37) << AlgorithmName(a);
    // nsga2 wastes nothing; moead's wrong guesses cost at most one generation each.
    EXPECT_LE(objective.count, a == Algorithm::kPagmoNsga2 ? 38 : 2 * 38) << AlgorithmName(a);
  }
}

TEST(Pagmo, MultiObjectiveGivesTheNonDominatedEvaluations) {
  for (Algorithm a : kMulti) {
    struct Keep : testing::RecordingSink {
    } sink;
    TwoBowls objective;
    TuneControl control;
    control.sink = &sink;
    const TuningResult r = Tune(MultiProblem(a, 600), objective, control);
    ASSERT_GE(r.pareto.size(), 5u) << AlgorithmName(a);
    for (const ParetoPoint& p : r.pareto) {
      // Every front point is an evaluation, and none of the evaluations dominates it.
      ASSERT_LT(p.index, static_cast<long>(sink.evaluations.size()));
      EXPECT_EQ(sink.evaluations[p.index].objectives, p.objectives);
      for (const EvaluationRecord& e : sink.evaluations) {
        EXPECT_FALSE(pagmo::pareto_dominance(e.objectives, p.objectives)) << AlgorithmName(a);
      }
    }
    // Every evaluation off the front is dominated by (or equal to) a front point.
    for (const EvaluationRecord& e : sink.evaluations) {
      bool covered = false;
      for (const ParetoPoint& p : r.pareto) {
        covered = covered || p.objectives == e.objectives || pagmo::pareto_dominance(p.objectives, e.objectives);
      }
      EXPECT_TRUE(covered) << AlgorithmName(a) << " evaluation " << e.index;
    }
    // The front reaches near both ends of the trade-off along b.
    double min_b = 1e9, max_b = -1e9;
    for (const ParetoPoint& p : r.pareto) {
      min_b = std::min(min_b, p.params.at("b"));
      max_b = std::max(max_b, p.params.at("b"));
    }
    EXPECT_LT(min_b, -0.5) << AlgorithmName(a);
    EXPECT_GT(max_b, 1.0) << AlgorithmName(a);
  }
}

TEST(Pagmo, MultiObjectiveResumeFollowsTheUninterruptedPath) {
  for (Algorithm a : kMulti) {
    const TuningProblem problem = MultiProblem(a, 80);
    testing::RecordingSink whole;
    TwoBowls o1;
    TuneControl c1;
    c1.sink = &whole;
    const TuningResult uninterrupted = Tune(problem, o1, c1);

    testing::RecordingSink second;
    TwoBowls o2;
    TuneControl c2;
    c2.sink = &second;
    c2.prior.assign(whole.evaluations.begin(), whole.evaluations.begin() + 29);
    c2.prior_baseline = whole.baseline;
    const TuningResult resumed = Tune(problem, o2, c2);
    EXPECT_EQ(resumed.replayed, 29) << AlgorithmName(a);
    EXPECT_FALSE(resumed.restarted_from_best);
    ASSERT_EQ(second.evaluations.size(), whole.evaluations.size() - 29);
    for (const EvaluationRecord& e : second.evaluations) EXPECT_EQ(e.params, whole.evaluations[e.index].params);
    ASSERT_EQ(resumed.pareto.size(), uninterrupted.pareto.size());
    for (size_t i = 0; i < resumed.pareto.size(); ++i) EXPECT_EQ(resumed.pareto[i].index, uninterrupted.pareto[i].index);
  }
}

}  // namespace
}  // namespace vt
