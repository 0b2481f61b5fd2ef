#include "server/codec/step_budget.h"

#include "engine/config_error.h"

namespace vt {

void StepBudget::CheckRun(const Scenario& s, const std::string& field) const {
  const long steps = StepCount(s);
  if (steps > max_steps_) {
    throw ConfigError(field, "T / h = " + std::to_string(steps) + " steps is over this server's budget of " +
                                 std::to_string(max_steps_) + " steps per run");
  }
}

void StepBudget::CheckEvaluation(const TuningSpec& spec) const {
  long steps = 0;
  for (const Scenario& s : spec.scenarios) steps += StepCount(s);
  for (const ScenarioEnsemble& e : spec.ensembles) steps += static_cast<long>(e.samples) * StepCount(e.base);
  if (steps > max_steps_) {
    throw ConfigError("scenarios", "one evaluation simulates " + std::to_string(steps) +
                                       " steps (T / h summed over the scenarios and ensemble samples), over this "
                                       "server's budget of " + std::to_string(max_steps_) + " steps");
  }
}

}  // namespace vt
