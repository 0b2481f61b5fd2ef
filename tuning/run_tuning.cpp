// ResolveTuning and RunTuning: a spec checked and made into its problem once,
// the search run over its scenarios, and its ensembles reported.
#include <memory>

#include "engine/controller_registry.h"
#include "tuner.h"

namespace vt {

ResolvedTuning ResolveTuning(TuningSpec spec) {
  ValidateTuningSpec(spec);
  // Start point and bounds from the defaults derived for the first scenario's vessel and reference
  // (an ensemble's base when the spec has ensembles only).
  const ControllerInfo& info = FindController(spec.controller);
  const Scenario& first = spec.scenarios.empty() ? spec.ensembles.front().base : spec.scenarios.front();
  TuningProblem problem{.space = BuildSearchSpace(spec, info.schema_for(GainContextFor(first)), info.ratio_rules),
                        .algorithm = spec.algorithm,
                        .local_refine = spec.local_refine,
                        .max_evals = spec.max_evals,
                        .max_seconds = spec.max_seconds,
                        .seed = spec.seed,
                        .keep_runs = spec.keep_runs,
                        .fixed = spec.fixed,
                        .objectives = spec.objectives.size(),
                        .threads = spec.threads,
                        .local_starts = spec.local_starts};
  return ResolvedTuning{std::move(spec), std::move(problem)};
}

namespace {

std::vector<EnsembleReport> ReportEnsembles(const TuningSpec& spec, const TuningProblem& problem,
                                            const TuningResult& result, TaskEvaluator& evaluator,
                                            const std::atomic<bool>& cancel) {
  std::vector<EnsembleReport> reports;
  if (!result.best) return reports;
  ParamMap best = problem.space.base();
  for (const auto& [k, v] : result.best->params) best[k] = v;
  size_t first = spec.scenarios.size();  // the samples follow the plain scenarios
  for (size_t k = 0; k < spec.ensembles.size(); ++k) {
    const ScenarioEnsemble& e = spec.ensembles[k];
    EnsembleReport r;
    r.base = e.base.name;
    r.samples = e.samples;
    r.seed = e.seed;
    r.held_out_seed = HeldOut(e).seed;
    r.metric = spec.objective.metric;
    auto slice = [&](const std::vector<ScenarioOutcome>& all) {
      return all.size() >= first + e.samples
                 ? std::vector<ScenarioOutcome>(all.begin() + first, all.begin() + first + e.samples)
                 : std::vector<ScenarioOutcome>{};
    };
    r.best = Distribute(e, r.metric, slice(result.best->scenarios));
    r.baseline = Distribute(e, r.metric, slice(result.baseline.scenarios));
    first += e.samples;
    if (result.status != TuningStatus::kCancelled) {
      SimulationObjective held(evaluator, HeldOutFirst(spec, k), 0, spec.objective, {}, {HeldOut(e)});
      auto outs = held.EvaluateBatch({best, problem.space.base()}, false, cancel);
      if (outs[0] && outs[1]) {
        r.has_held_out = true;
        r.held_out_best = Distribute(e, r.metric, outs[0]->scenarios);
        r.held_out_baseline = Distribute(e, r.metric, outs[1]->scenarios);
      }
    }
    reports.push_back(std::move(r));
  }
  return reports;
}

}  // namespace

TuningResult RunTuning(const TuningSpec& spec, const TuneControl& control) {
  return RunTuning(ResolveTuning(spec), control);
}

TuningResult RunTuning(const ResolvedTuning& tuning, const TuneControl& control) {
  const TuningSpec& spec = tuning.spec;
  const TuningProblem& problem = tuning.problem;
  std::unique_ptr<TaskEvaluator> local;
  if (!control.evaluator)
    local = std::make_unique<LocalEvaluator>(spec.controller, JobScenarios(spec), spec.objective, spec.threads);
  TaskEvaluator& evaluator = control.evaluator ? *control.evaluator : *local;
  SimulationObjective objective(evaluator, 0, spec.scenarios.size(), spec.objective, spec.objectives, spec.ensembles);
  TuningResult result = Tune(problem, objective, control);
  static const std::atomic<bool> never{false};
  result.ensembles = ReportEnsembles(spec, problem, result, evaluator, control.cancel ? *control.cancel : never);
  return result;
}

}  // namespace vt
