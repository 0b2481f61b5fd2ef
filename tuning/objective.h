#pragma once
/// What the tuner minimises. An Objective maps a full parameter map to one
/// finite number; SimulationObjective runs every scenario of the spec with the
/// candidate (metrics only unless the runs are kept) and combines the costs.
/// Tests give their own Objective with a known minimum.
#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/metrics.h"
#include "engine/record.h"
#include "ensemble.h"
#include "search_space.h"
#include "task_evaluator.h"
#include "tuning_spec.h"

namespace vt {

/// The finite value a diverging scenario costs: kDivergencePenalty x (2 - t_div / T),
/// so a later divergence is still better than an earlier one and NLopt never sees NaN.
inline constexpr double kDivergencePenalty = 1e10;

struct EvaluationOutcome {
  double objective{0.0};          ///< finite
  std::vector<double> objectives;  ///< a multi-objective job's values, in the spec's order (finite)
  bool diverged{false};            ///< some scenario diverged (objective is the penalty)
  std::vector<ScenarioOutcome> scenarios;
};

class Objective {
 public:
  virtual ~Objective() = default;
  /// nullopt when `cancel` was set before every scenario ran. A candidate that
  /// misbehaves gets a penalty, not an exception; exceptions mean a bug or bad
  /// configuration and end the job.
  virtual std::optional<EvaluationOutcome> Evaluate(const ParamMap& params, bool keep_records,
                                                    const std::atomic<bool>& cancel) = 0;
  /// Every candidate of a generation at once; element i is Evaluate(candidates[i]).
  /// The default runs them one after another; SimulationObjective runs every
  /// (candidate, scenario) pair on its threads.
  virtual std::vector<std::optional<EvaluationOutcome>> EvaluateBatch(const std::vector<ParamMap>& candidates,
                                                                      bool keep_records,
                                                                      const std::atomic<bool>& cancel);
  /// Simulations one evaluation runs (what a batch of one candidate gives the threads to do).
  virtual size_t TasksPerEvaluation() const { return 1; }
};

/// The per-axis values of a tracking metric named in ObjectiveMetricNames.
const Axis3& MetricAxes(const std::string& name, const Metrics& m);
/// The cost of one scenario's metrics as the spec's objective says.
double ScenarioCost(const ObjectiveSpec& spec, const Metrics& m, double horizon);
/// Consecutive scenarios that count as one: a plain scenario alone, or the
/// samples of an ensemble, whose value is the ensemble's aggregate.
struct ScenarioGroup {
  size_t first{0};
  size_t count{1};
  const ScenarioEnsemble* ensemble{nullptr};
};

/// One group per scenario.
std::vector<ScenarioGroup> SingleGroups(size_t scenarios);
/// Sum or max over the groups of each group's value.
double Aggregate(const ObjectiveSpec& spec, const std::vector<ScenarioGroup>& groups,
                 const std::vector<ScenarioOutcome>& scenarios);
/// The value of each term, combined like Aggregate; a diverged scenario costs
/// its divergence penalty in every term.
std::vector<double> ObjectiveValues(const ObjectiveSpec& spec, const std::vector<ObjectiveTerm>& terms,
                                    const std::vector<ScenarioGroup>& groups,
                                    const std::vector<ScenarioOutcome>& scenarios);

class SimulationObjective final : public Objective {
 public:
  /// `threads` workers run the scenarios of the candidates in parallel;
  /// `terms` (multi-objective jobs) fill EvaluationOutcome::objectives. The
  /// samples of each ensemble run after the plain scenarios, in order.
  SimulationObjective(std::string controller, std::vector<Scenario> scenarios, ObjectiveSpec spec, int threads,
                      std::vector<ObjectiveTerm> terms = {}, std::vector<ScenarioEnsemble> ensembles = {});
  /// The same on `evaluator`, whose scenarios from `first` on are this
  /// objective's: `plain` scenarios, then each ensemble's samples.
  SimulationObjective(TaskEvaluator& evaluator, size_t first, size_t plain, ObjectiveSpec spec,
                      std::vector<ObjectiveTerm> terms = {}, std::vector<ScenarioEnsemble> ensembles = {});
  std::optional<EvaluationOutcome> Evaluate(const ParamMap& params, bool keep_records,
                                            const std::atomic<bool>& cancel) override;
  std::vector<std::optional<EvaluationOutcome>> EvaluateBatch(const std::vector<ParamMap>& candidates,
                                                              bool keep_records,
                                                              const std::atomic<bool>& cancel) override;
  size_t TasksPerEvaluation() const override { return count_; }

 private:
  std::unique_ptr<TaskEvaluator> owned_;  ///< the first constructor's local threads
  TaskEvaluator& evaluator_;
  size_t first_{0};
  size_t count_{0};  ///< scenarios per candidate
  ObjectiveSpec spec_;
  std::vector<ObjectiveTerm> terms_;
  std::vector<ScenarioEnsemble> ensembles_;
  std::vector<ScenarioGroup> groups_;
};

}  // namespace vt
