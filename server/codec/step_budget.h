#pragma once
/// The server's budget of simulated steps (T / h): one run of POST /api/runs,
/// /api/compare and the scenario preview, and one evaluation of a tuning (every
/// scenario and every ensemble sample together, so a spec cannot buy a hundred
/// runs' worth of work per evaluation by splitting it into scenarios).
#include <string>

#include "engine/scenario.h"
#include "tuning/tuning_spec.h"

namespace vt {

class StepBudget {
 public:
  explicit StepBudget(long max_steps) : max_steps_(max_steps) {}
  long max_steps() const { return max_steps_; }
  /// ConfigError(field) when one run of `s` is over the budget.
  void CheckRun(const Scenario& s, const std::string& field) const;
  /// ConfigError("scenarios") when one evaluation of the spec is over the budget.
  void CheckEvaluation(const TuningSpec& spec) const;

 private:
  long max_steps_;
};

}  // namespace vt
