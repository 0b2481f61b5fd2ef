#include "objective.h"

#include <algorithm>
#include <cmath>

#include "engine/controller_registry.h"
#include "engine/simulator.h"

namespace vt {
namespace {

const Axis3& MetricAxes(const std::string& name, const Metrics& m) {
  if (name == "itae_vs_filtered") return m.itae_vs_filtered;
  if (name == "iae") return m.iae;
  if (name == "ise") return m.ise;
  if (name == "max_error_after_settle") return m.max_error_after_settle;
  return m.itae;
}

}  // namespace

double ScenarioCost(const ObjectiveSpec& spec, const Metrics& m, double horizon) {
  if (m.diverged) {
    const double ran = std::isfinite(m.diverged_at) ? std::clamp(m.diverged_at / horizon, 0.0, 1.0) : 0.0;
    return kDivergencePenalty * (2.0 - ran);
  }
  const Axis3& e = MetricAxes(spec.metric, m);
  double cost = 0.0;
  for (int i = 0; i < 3; ++i) {
    cost += spec.weights[i] * e[i] + spec.effort_weight * m.control_energy[i] +
            spec.saturation_weight * m.saturated_fraction[i];
    if (spec.tv_weight != 0.0) cost += spec.tv_weight * m.total_variation[i];
  }
  // A run that stays finite but whose cost is not (overflowed integrals) is
  // treated as diverged from the start.
  return std::isfinite(cost) ? std::min(cost, kDivergencePenalty) : 2.0 * kDivergencePenalty;
}

double Aggregate(const ObjectiveSpec& spec, const std::vector<ScenarioOutcome>& scenarios) {
  double total = 0.0;
  for (size_t i = 0; i < scenarios.size(); ++i) {
    const double w = spec.scenario_weights.empty() ? 1.0 : spec.scenario_weights[i];
    const double cost = w == 1.0 ? scenarios[i].cost : w * scenarios[i].cost;
    total = spec.aggregate == Aggregate::kMax ? std::max(total, cost) : total + cost;
  }
  return total;
}

SimulationObjective::SimulationObjective(std::string controller, std::vector<Scenario> scenarios, ObjectiveSpec spec,
                                         int threads)
    : controller_(std::move(controller)),
      scenarios_(std::move(scenarios)),
      spec_(std::move(spec)),
      pool_(std::min<int>(threads, static_cast<int>(scenarios_.size()))) {}

std::optional<EvaluationOutcome> SimulationObjective::Evaluate(const ParamMap& params, bool keep_records,
                                                               const std::atomic<bool>& cancel) {
  EvaluationOutcome out;
  out.scenarios.resize(scenarios_.size());
  std::vector<char> ran(scenarios_.size(), 0);
  ControllerConfig config;
  config.name = controller_;
  config.params = params;
  pool_.Run(scenarios_.size(), [&](size_t i) {
    if (cancel.load(std::memory_order_relaxed)) return;
    // Parameters the search leaves out take the defaults derived for this scenario.
    auto controller = MakeController(config, scenarios_[i]);
    SimOptions options;
    options.record = keep_records;
    SimResult r = Simulate(scenarios_[i], *controller, options);
    ScenarioOutcome& s = out.scenarios[i];
    s.scenario = scenarios_[i].name;
    s.cost = ScenarioCost(spec_, r.metrics, scenarios_[i].T);
    s.metrics = r.metrics;
    if (keep_records) s.record = std::move(r.record);
    ran[i] = 1;
  });
  if (std::find(ran.begin(), ran.end(), 0) != ran.end()) return std::nullopt;
  for (const ScenarioOutcome& s : out.scenarios) out.diverged = out.diverged || s.metrics.diverged;
  out.objective = Aggregate(spec_, out.scenarios);
  return out;
}

}  // namespace vt
