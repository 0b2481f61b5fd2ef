#include "task_evaluator.h"

#include <time.h>

#include "engine/controller_registry.h"
#include "engine/simulator.h"
#include "ensemble.h"
#include "objective.h"

namespace vt {
namespace {

double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

std::vector<Scenario> JobScenarios(const TuningSpec& spec) {
  std::vector<Scenario> all = spec.scenarios;
  for (const ScenarioEnsemble& e : spec.ensembles) {
    for (Scenario& s : DrawEnsemble(e)) all.push_back(std::move(s));
  }
  for (const ScenarioEnsemble& e : spec.ensembles) {
    for (Scenario& s : DrawEnsemble(HeldOut(e))) all.push_back(std::move(s));
  }
  return all;
}

size_t HeldOutFirst(const TuningSpec& spec, size_t e) {
  size_t first = spec.scenarios.size();
  for (const ScenarioEnsemble& x : spec.ensembles) first += static_cast<size_t>(x.samples);
  for (size_t i = 0; i < e; ++i) first += static_cast<size_t>(HeldOut(spec.ensembles[i]).samples);
  return first;
}

std::optional<ScenarioOutcome> RunScenarioTask(const std::string& controller, const Scenario& scenario,
                                               const ObjectiveSpec& objective, const ParamMap& params,
                                               bool keep_records, const std::atomic<bool>* stop) {
  ControllerConfig config;
  config.name = controller;
  config.params = params;
  // Parameters the search leaves out take the defaults derived for this scenario.
  auto made = MakeController(config, scenario);
  SimOptions options;
  options.record = keep_records;
  options.stop = stop;
  SimResult r = Simulate(scenario, *made, options);
  // Cut short by the cancel: a partial run is no evaluation.
  if (r.stopped) return std::nullopt;
  ScenarioOutcome s;
  s.scenario = scenario.name;
  s.cost = ScenarioCost(objective, r.metrics, scenario.T);
  s.metrics = r.metrics;
  if (keep_records) s.record = std::move(r.record);
  return s;
}

LocalEvaluator::LocalEvaluator(std::string controller, std::vector<Scenario> scenarios, ObjectiveSpec objective,
                               int threads)
    : controller_(std::move(controller)),
      scenarios_(std::move(scenarios)),
      objective_(std::move(objective)),
      pool_(threads) {}

std::vector<std::optional<ScenarioOutcome>> LocalEvaluator::Run(const std::vector<ScenarioTask>& tasks,
                                                                bool keep_records, const std::atomic<bool>& cancel) {
  std::vector<double> predicted(tasks.size());
  for (size_t k = 0; k < tasks.size(); ++k) predicted[k] = costs_.Predict(*tasks[k].params, tasks[k].scenario);
  const std::vector<size_t> order = LongestFirst(predicted);
  std::vector<std::optional<ScenarioOutcome>> out(tasks.size());
  std::vector<double> cpu(tasks.size(), 0.0);
  // The pool hands out its items in index order; item i is task order[i].
  // Each task writes only its own slot, so the result does not depend on
  // which thread ran what, nor on the order.
  pool_.Run(tasks.size(), [&](size_t i) {
    const size_t k = order[i];
    if (cancel.load(std::memory_order_relaxed)) return;
    const double t0 = ThreadCpuSeconds();
    out[k] = RunScenarioTask(controller_, scenarios_.at(tasks[k].scenario), objective_, *tasks[k].params,
                             keep_records, &cancel);
    cpu[k] = ThreadCpuSeconds() - t0;
  });
  for (size_t k = 0; k < tasks.size(); ++k) {
    if (out[k]) costs_.Add(*tasks[k].params, tasks[k].scenario, cpu[k]);
  }
  if (observer_) {
    std::vector<double> cpu_handed, predicted_handed;
    for (size_t k : order) {
      cpu_handed.push_back(cpu[k]);
      predicted_handed.push_back(predicted[k]);
    }
    observer_->OnBatch(cpu_handed, predicted_handed);
  }
  return out;
}

}  // namespace vt
