#include "objective.h"

#include <algorithm>
#include <cmath>


namespace vt {

const Axis3& MetricAxes(const std::string& name, const Metrics& m) {
  if (name == "itae_vs_filtered") return m.itae_vs_filtered;
  if (name == "iae") return m.iae;
  if (name == "ise") return m.ise;
  if (name == "max_error_after_settle") return m.max_error_after_settle;
  return m.itae;
}

namespace {

double TermCost(const ObjectiveTerm& term, const Metrics& m) {
  const Axis3& e = term.metric == "effort"       ? m.control_energy
                   : term.metric == "saturation" ? m.saturated_fraction
                                                 : MetricAxes(term.metric, m);
  double cost = 0.0;
  for (int i = 0; i < 3; ++i) cost += term.weights[i] * e[i];
  return cost;
}

double Combine(enum Aggregate aggregate, double total, double cost) {
  return aggregate == Aggregate::kMax ? std::max(total, cost) : total + cost;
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

std::vector<ScenarioGroup> SingleGroups(size_t scenarios) {
  std::vector<ScenarioGroup> groups(scenarios);
  for (size_t i = 0; i < scenarios; ++i) groups[i].first = i;
  return groups;
}

namespace {

template <class Cost>
double Grouped(const ObjectiveSpec& spec, const std::vector<ScenarioGroup>& groups,
               const std::vector<ScenarioOutcome>& scenarios, Cost cost) {
  double total = 0.0;
  std::vector<double> costs;
  for (const ScenarioGroup& g : groups) {
    costs.clear();
    for (size_t i = g.first; i < g.first + g.count; ++i) costs.push_back(cost(scenarios[i]));
    // scenario_weights weigh the plain scenarios (the first entries); an ensemble counts with weight 1.
    const double w = !g.ensemble && g.first < spec.scenario_weights.size() ? spec.scenario_weights[g.first] : 1.0;
    const double value = g.ensemble ? AggregateCosts(*g.ensemble, costs) : costs.front();
    total = Combine(spec.aggregate, total, w == 1.0 ? value : w * value);
  }
  return total;
}

}  // namespace

double Aggregate(const ObjectiveSpec& spec, const std::vector<ScenarioGroup>& groups,
                 const std::vector<ScenarioOutcome>& scenarios) {
  return Grouped(spec, groups, scenarios, [](const ScenarioOutcome& s) { return s.cost; });
}

std::vector<double> ObjectiveValues(const ObjectiveSpec& spec, const std::vector<ObjectiveTerm>& terms,
                                    const std::vector<ScenarioGroup>& groups,
                                    const std::vector<ScenarioOutcome>& scenarios) {
  std::vector<double> values;
  for (const ObjectiveTerm& term : terms) {
    values.push_back(Grouped(spec, groups, scenarios, [&](const ScenarioOutcome& s) {
      // A diverged run's integrals are cut short: it costs the penalty instead.
      const double c = s.metrics.diverged ? s.cost : TermCost(term, s.metrics);
      return std::isfinite(c) ? std::min(c, kDivergencePenalty) : 2.0 * kDivergencePenalty;
    }));
  }
  return values;
}

std::vector<std::optional<EvaluationOutcome>> Objective::EvaluateBatch(const std::vector<ParamMap>& candidates,
                                                                       bool keep_records,
                                                                       const std::atomic<bool>& cancel) {
  std::vector<std::optional<EvaluationOutcome>> out;
  out.reserve(candidates.size());
  for (const ParamMap& c : candidates) out.push_back(Evaluate(c, keep_records, cancel));
  return out;
}

namespace {

/// The plain scenarios followed by the samples of each ensemble.
std::vector<Scenario> WithSamples(std::vector<Scenario> scenarios, const std::vector<ScenarioEnsemble>& ensembles) {
  for (const ScenarioEnsemble& e : ensembles) {
    for (Scenario& s : DrawEnsemble(e)) scenarios.push_back(std::move(s));
  }
  return scenarios;
}

}  // namespace

SimulationObjective::SimulationObjective(std::string controller, std::vector<Scenario> scenarios, ObjectiveSpec spec,
                                         int threads, std::vector<ObjectiveTerm> terms,
                                         std::vector<ScenarioEnsemble> ensembles)
    : owned_(std::make_unique<LocalEvaluator>(std::move(controller), WithSamples(scenarios, ensembles), spec, threads)),
      evaluator_(*owned_),
      first_(0),
      count_(scenarios.size()),
      spec_(std::move(spec)),
      terms_(std::move(terms)),
      ensembles_(std::move(ensembles)),
      groups_(SingleGroups(scenarios.size())) {
  for (const ScenarioEnsemble& e : ensembles_) {
    groups_.push_back({count_, static_cast<size_t>(e.samples), &e});
    count_ += static_cast<size_t>(e.samples);
  }
}

SimulationObjective::SimulationObjective(TaskEvaluator& evaluator, size_t first, size_t plain, ObjectiveSpec spec,
                                         std::vector<ObjectiveTerm> terms, std::vector<ScenarioEnsemble> ensembles)
    : evaluator_(evaluator),
      first_(first),
      count_(plain),
      spec_(std::move(spec)),
      terms_(std::move(terms)),
      ensembles_(std::move(ensembles)),
      groups_(SingleGroups(plain)) {
  for (const ScenarioEnsemble& e : ensembles_) {
    groups_.push_back({count_, static_cast<size_t>(e.samples), &e});
    count_ += static_cast<size_t>(e.samples);
  }
}

std::optional<EvaluationOutcome> SimulationObjective::Evaluate(const ParamMap& params, bool keep_records,
                                                               const std::atomic<bool>& cancel) {
  return std::move(EvaluateBatch({params}, keep_records, cancel).front());
}

std::vector<std::optional<EvaluationOutcome>> SimulationObjective::EvaluateBatch(
    const std::vector<ParamMap>& candidates, bool keep_records, const std::atomic<bool>& cancel) {
  const size_t per = count_;
  // Task k is (candidate k / per, scenario k % per).
  std::vector<ScenarioTask> tasks(candidates.size() * per);
  for (size_t k = 0; k < tasks.size(); ++k) tasks[k] = {&candidates[k / per], first_ + k % per};
  std::vector<std::optional<ScenarioOutcome>> ran = evaluator_.Run(tasks, keep_records, cancel);
  std::vector<std::optional<EvaluationOutcome>> result(candidates.size());
  for (size_t c = 0; c < candidates.size(); ++c) {
    const auto begin = ran.begin() + static_cast<std::ptrdiff_t>(c * per);
    // A scenario cut short by the cancel: the candidate counts as not run.
    if (std::any_of(begin, begin + static_cast<std::ptrdiff_t>(per), [](const auto& s) { return !s; })) continue;
    EvaluationOutcome out;
    out.scenarios.reserve(per);
    for (auto it = begin; it != begin + static_cast<std::ptrdiff_t>(per); ++it) out.scenarios.push_back(std::move(**it));
    for (const ScenarioOutcome& s : out.scenarios) out.diverged = out.diverged || s.metrics.diverged;
    out.objective = Aggregate(spec_, groups_, out.scenarios);
    if (!terms_.empty()) out.objectives = ObjectiveValues(spec_, terms_, groups_, out.scenarios);
    result[c] = std::move(out);
  }
  return result;
}

}  // namespace vt
