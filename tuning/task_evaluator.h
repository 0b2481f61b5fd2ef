#pragma once
/// Where a tuning job's simulations run. Evaluating a candidate is one task per
/// scenario: the candidate's parameters on one scenario of the job's list
/// (JobScenarios). A TaskEvaluator runs a batch of tasks and hands back each
/// outcome at its task's index, never in the order they finished, so the
/// search above it sees the same values whether the tasks ran on one thread,
/// on many (LocalEvaluator) or on other machines (the MPI work queue).
#include <atomic>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/metrics.h"
#include "engine/record.h"
#include "engine/scenario.h"
#include "search_space.h"
#include "task_cost_model.h"
#include "thread_pool.h"
#include "tuning_spec.h"

namespace vt {

struct ScenarioOutcome {
  std::string scenario;
  Metrics metrics;
  double cost{0.0};
  Record record;  ///< empty unless the evaluation was asked to keep its runs
};

struct ScenarioTask {
  const ParamMap* params{nullptr};  ///< the full parameter map the controller is made with
  size_t scenario{0};               ///< index into the job's scenario list
};

/// The evaluations cannot go on for a reason outside the job (a worker of the
/// MPI job died or stopped answering): what was stored stays valid and the job
/// is resumable, so it ends interrupted rather than failed.
class EvaluatorLost : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class TaskEvaluator {
 public:
  virtual ~TaskEvaluator() = default;
  /// Element k is the outcome of tasks[k], nullopt when `cancel` stopped it
  /// before or while it ran. Throws what a task threw (the first by index,
  /// once all have ended), or EvaluatorLost.
  virtual std::vector<std::optional<ScenarioOutcome>> Run(const std::vector<ScenarioTask>& tasks, bool keep_records,
                                                          const std::atomic<bool>& cancel) = 0;
};

/// Every scenario a job simulates, in the order tasks name them: the plain
/// scenarios, the samples of each ensemble, then the held-out samples of each
/// ensemble. The same on every machine for the same spec.
std::vector<Scenario> JobScenarios(const TuningSpec& spec);
/// Where the held-out samples of spec.ensembles[e] start in JobScenarios.
size_t HeldOutFirst(const TuningSpec& spec, size_t e);

/// One task: the controller made for the scenario with `params`, simulated
/// (metrics only unless keep_records) and costed as `objective` says; nullopt
/// when `stop` cut the run short.
std::optional<ScenarioOutcome> RunScenarioTask(const std::string& controller, const Scenario& scenario,
                                               const ObjectiveSpec& objective, const ParamMap& params,
                                               bool keep_records, const std::atomic<bool>* stop);

/// Told, for every batch, each task's thread CPU time and its predicted cost
/// (TaskCostModel; 0 when unknown), both in the order the tasks were handed
/// out (a benchmark's model of how the batches would spread over free cores).
class BatchObserver {
 public:
  virtual ~BatchObserver() = default;
  virtual void OnBatch(const std::vector<double>& cpu_seconds, const std::vector<double>& predicted) = 0;
};

/// The tasks on this machine's threads (the calling one included), handed out
/// longest predicted first (TaskCostModel, learnt from this evaluator's own
/// tasks), so that a long task does not start last and run alone.
class LocalEvaluator final : public TaskEvaluator {
 public:
  LocalEvaluator(std::string controller, std::vector<Scenario> scenarios, ObjectiveSpec objective, int threads);
  std::vector<std::optional<ScenarioOutcome>> Run(const std::vector<ScenarioTask>& tasks, bool keep_records,
                                                  const std::atomic<bool>& cancel) override;
  /// Reports every batch from now on (nullptr: stop).
  void set_observer(BatchObserver* observer) { observer_ = observer; }

 private:
  std::string controller_;
  std::vector<Scenario> scenarios_;
  ObjectiveSpec objective_;
  ThreadPool pool_;
  TaskCostModel costs_;
  BatchObserver* observer_{nullptr};
};

}  // namespace vt
