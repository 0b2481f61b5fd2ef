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
#include "search_space.h"
#include "thread_pool.h"
#include "tuning_spec.h"

namespace vt {

/// The finite value a diverging scenario costs: kDivergencePenalty x (2 - t_div / T),
/// so a later divergence is still better than an earlier one and NLopt never sees NaN.
inline constexpr double kDivergencePenalty = 1e10;

struct ScenarioOutcome {
  std::string scenario;
  Metrics metrics;
  double cost{0.0};
  Record record;  ///< empty unless the evaluation was asked to keep its runs
};

struct EvaluationOutcome {
  double objective{0.0};  ///< finite
  bool diverged{false};   ///< some scenario diverged (objective is the penalty)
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
};

/// The cost of one scenario's metrics as the spec's objective says.
double ScenarioCost(const ObjectiveSpec& spec, const Metrics& m, double horizon);
/// Sum or max of the scenario costs.
double Aggregate(const ObjectiveSpec& spec, const std::vector<ScenarioOutcome>& scenarios);

class SimulationObjective final : public Objective {
 public:
  /// `threads` workers run the scenarios of one candidate in parallel.
  SimulationObjective(std::string controller, std::vector<Scenario> scenarios, ObjectiveSpec spec, int threads);
  std::optional<EvaluationOutcome> Evaluate(const ParamMap& params, bool keep_records,
                                            const std::atomic<bool>& cancel) override;

 private:
  std::string controller_;
  std::vector<Scenario> scenarios_;
  ObjectiveSpec spec_;
  ThreadPool pool_;
};

}  // namespace vt
