#pragma once
/// The tuning spec, evaluations and results as JSON, for the CLI
/// (`vesseltune tune --spec`), the HTTP API (/api/tunings) and storage.
///   {"controller":"tlc", "scenarios":["paper-case1", {...}],
///    "parameters":[{"name":"omega_11","min":..,"max":..,"scale":"log"|"linear"}],
///    "fixed":{...}, "objective":{"metric":"itae","weights":[1,1,1],"aggregate":"sum"|"max",
///    "effort_weight":0,"saturation_weight":0,"tv_weight":0,"scenario_weights":[..]},
///    "objectives":[{"metric":"itae"},{"metric":"effort"}], "constraints":["kinetic_bandwidth_ratio>=3"],
///    "algorithm":"auto", "local_refine":true, "local_starts":1,
///    "max_evals":N, "max_seconds":S, "seed":K,
///    "threads":P, "keep_runs":"best"|"all"|"none"}
/// Errors are ConfigError naming the field ("objective.weights", "parameters[2].min").
#include "server/codec/json_io.h"
#include "server/codec/scenario_catalog.h"
#include "tuning/tuner.h"

namespace vt {

/// Parses the JSON (types, ranges, known fields); what the spec means as a
/// whole (its controller, parameters, constraints) is checked once, by
/// ResolveTuning, which its caller runs next.
TuningSpec TuningSpecFromJson(const json& j, const ScenarioCatalog& catalog);
/// TuningSpecFromJson + ResolveTuning: a spec that parses here will run.
ResolvedTuning ResolvedTuningFromJson(const json& j, const ScenarioCatalog& catalog);
/// The same shape back; built-in scenarios left unchanged are printed by name.
json TuningSpecToJson(const TuningSpec& spec);

/// One evaluation as the API shows it and the store keeps it (index, stage,
/// params, objective, search_value, feasible, requested, diverged, seconds,
/// best_index, best_objective, scenarios: [{scenario, cost, metrics}]).
json EvaluationToJson(const EvaluationRecord& e);
/// Back from the stored pieces (params, objective, the rest), for resume.
EvaluationRecord EvaluationFromJson(const json& j);

/// The progress event of one evaluation (SSE, CLI): done, budget, best, elapsed, eta, stage.
json ProgressToJson(const TuningProgress& p);

/// `vesseltune tune --json`: {"best":{"objective":..,"params":{..}},
/// "baseline":{"objective":..}, "evaluations":N, "seconds":S, "id":..,
/// "ensembles":[EnsembleReportToJson..], "pareto":[{index, params, objectives}]}
/// (id null when nothing was stored; best null when no evaluation ran; pareto
/// empty unless the job is multi-objective).
json TuningResultToJson(const TuningResult& r, const json& id);

}  // namespace vt
