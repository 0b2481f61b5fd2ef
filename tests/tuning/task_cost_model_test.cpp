// The task cost model: it learns which parameter drives a task's cost and
// predicts the order of new tasks; LocalEvaluator hands a batch out longest
// predicted first and still gives every outcome at its task's index, the same
// values as in task order.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/controller_registry.h"
#include "tuning/task_cost_model.h"
#include "tuning/task_evaluator.h"

namespace vt {
namespace {

// Whether measured CPU times follow the optimised build's cost structure.
// Sanitizers instrument memory accesses, not the NTD's register arithmetic,
// so under them 100 sub-steps need not cost more than one (measured: a
// h1 = 1e-4 task took 0.047 s against 0.061 s for h1 = 1e-2 under ASan).
#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define VT_SANITIZED_BUILD 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define VT_SANITIZED_BUILD 1
#endif
#ifdef VT_SANITIZED_BUILD
constexpr bool kTimesFollowTheCosts = false;
#else
constexpr bool kTimesFollowTheCosts = true;
#endif

TEST(TaskCostModel, LongestFirstSortsDescendingAndKeepsTiesInOrder) {
  EXPECT_EQ(LongestFirst({1.0, 3.0, 3.0, 2.0, 0.0}), (std::vector<size_t>{1, 2, 3, 0, 4}));
  EXPECT_EQ(LongestFirst({0.0, 0.0, 0.0}), (std::vector<size_t>{0, 1, 2}));
}

TEST(TaskCostModel, LearnsTheParameterThatDrivesTheCost) {
  TaskCostModel model;
  EXPECT_EQ(model.Predict({{"h1", 0.01}, {"k", 3.0}}, 0), 0.0);  // nothing measured: no preference
  // The cost is h / h1 sub-steps; "k" varies as much but costs nothing, and
  // unweighted it would make the neighbours random.
  unsigned state = 12345;
  const auto next = [&] {
    state = state * 1103515245u + 12345u;
    return static_cast<double>((state >> 8) % 10000) / 10000.0;
  };
  for (int i = 0; i < 60; ++i) {
    const double h1 = std::pow(10.0, -4.0 + 2.0 * next());
    const double k = std::pow(10.0, 3.0 * next());
    model.Add({{"h1", h1}, {"k", k}}, 0, 1e-3 * 0.01 / h1);
  }
  const std::vector<double> h1s = {5e-3, 2e-4, 1e-3, 3e-3};  // costs 2, 50, 10, 3.3 ms
  std::vector<double> predicted;
  for (size_t i = 0; i < h1s.size(); ++i) {
    predicted.push_back(model.Predict({{"h1", h1s[i]}, {"k", i % 2 ? 1.0 : 900.0}}, 0));
  }
  EXPECT_EQ(LongestFirst(predicted), (std::vector<size_t>{1, 2, 3, 0}));
  EXPECT_NEAR(std::log(predicted[1]), std::log(0.05), std::log(2.0));  // within a factor of 2
  EXPECT_EQ(model.Predict({{"h1", 2e-4}, {"k", 1.0}}, 1), 0.0);        // another scenario: its own samples
  EXPECT_EQ(model.Predict({{"h1", 2e-4}}, 0), 0.0);                    // another parameter set
}

TEST(TaskCostModel, PredictsFromTheNewestPointsOnceFull) {
  TaskCostModel model;
  const auto add_ladder = [&](double scale) {
    for (int i = 0; i < 1024; ++i) {
      const double h1 = std::pow(10.0, -4.0 + 2.0 * i / 1023.0);
      model.Add({{"h1", h1}}, 0, scale * 0.01 / h1);
    }
  };
  add_ladder(1e-3);
  EXPECT_NEAR(model.Predict({{"h1", 1e-3}}, 0), 1e-2, 1e-3);
  add_ladder(1e-2);  // the machine got ten times slower: the old points are gone
  EXPECT_NEAR(model.Predict({{"h1", 1e-3}}, 0), 1e-1, 1e-2);
}

class Recorder final : public BatchObserver {
 public:
  void OnBatch(const std::vector<double>& cpu, const std::vector<double>& predicted) override {
    batches.push_back(cpu);
    predictions.push_back(predicted);
  }
  std::vector<std::vector<double>> batches, predictions;
};

TEST(LocalEvaluator, HandsOutTheLongestPredictedTaskFirstWithResultsAtTheirIndex) {
  Scenario scenario = FindScenario("paper-case1");
  scenario.T = 20.0;
  ParamMap base = ParamValues::Resolve(FindController("tlc").schema, {}).values();
  base["ntd_closed_form"] = 0;  // every NTD sub-step simulated: the cost follows h / h1
  const auto with_h1 = [&](double h1) {
    ParamMap p = base;
    p["h1"] = h1;
    return p;
  };
  const std::atomic<bool> no{false};
  LocalEvaluator learnt("tlc", {scenario}, ObjectiveSpec{}, 1);
  Recorder recorder;
  learnt.set_observer(&recorder);
  std::vector<ParamMap> ladder;
  for (double h1 : {1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3, 1e-2}) ladder.push_back(with_h1(h1));
  std::vector<ScenarioTask> tasks;
  for (const ParamMap& p : ladder) tasks.push_back({&p, 0});
  learnt.Run(tasks, false, no);
  ASSERT_EQ(recorder.predictions.size(), 1u);
  EXPECT_EQ(recorder.predictions[0], std::vector<double>(ladder.size(), 0.0));  // nothing known: task order
  if (kTimesFollowTheCosts) {
    EXPECT_GT(recorder.batches[0].front(), 2.0 * recorder.batches[0].back());  // 100 sub-steps against 1 (about 7x)
  }

  // Cheapest first in task order: handed out reversed.
  const std::vector<ParamMap> batch = {with_h1(1e-2), with_h1(1.2e-3), with_h1(1.2e-4)};
  tasks.clear();
  for (const ParamMap& p : batch) tasks.push_back({&p, 0});
  const auto ordered = learnt.Run(tasks, false, no);
  ASSERT_EQ(recorder.predictions.size(), 2u);
  const std::vector<double>& handed = recorder.predictions[1];
  EXPECT_GT(handed[0], handed[1]);
  EXPECT_GT(handed[1], handed[2]);
  if (kTimesFollowTheCosts) {
    EXPECT_GT(recorder.batches[1][0], 2.0 * recorder.batches[1][2]);  // the h1 = 1.2e-4 task went first
  }

  LocalEvaluator fresh("tlc", {scenario}, ObjectiveSpec{}, 2);  // no history: task order, two threads
  const auto plain = fresh.Run(tasks, false, no);
  ASSERT_EQ(ordered.size(), plain.size());
  for (size_t k = 0; k < plain.size(); ++k) {
    ASSERT_TRUE(ordered[k] && plain[k]);
    EXPECT_EQ(ordered[k]->cost, plain[k]->cost) << k;
    EXPECT_EQ(ordered[k]->metrics.itae, plain[k]->metrics.itae) << k;
  }
  EXPECT_NE(plain[0]->cost, plain[2]->cost);  // the slots are distinguishable
}

}  // namespace
}  // namespace vt
