#pragma once
/// A scenario ensemble and its reports as JSON (docs/tuning.md):
///   {"base": "paper-case2" | {scenario}, "samples": 64, "seed": 7,
///    "vary": {"vessel.m11": {"rel_uniform": 0.2}, "theta": {"normal": 0.1},
///             "tau_max": {"uniform": [lo, hi]}, ...},
///    "aggregate": "mean"|"max"|"cvar"|"quantile", "alpha": 0.1, "q": 0.9,
///    "held_out_seed": 8}
/// In a tuning spec it is a scenario entry {"ensemble": {...}}. Errors are
/// ConfigError naming the full path under `field`
/// ("scenarios[2].ensemble.vary.vessel.m11.rel_uniform").
#include "server/codec/json_io.h"
#include "server/codec/scenario_catalog.h"
#include "tuning/ensemble.h"
#include "tuning/ensemble_report.h"

namespace vt {

/// Parses and validates (every drawn sample runnable). The base is resolved
/// by name as a plain scenario entry is.
ScenarioEnsemble EnsembleFromJson(const json& j, const ScenarioCatalog& catalog, const std::string& field);
/// An ensemble file of `vesseltune scenarios sample`: {"ensemble": {...}} or
/// the inner object alone.
ScenarioEnsemble EnsembleFileFromJson(const json& j, const ScenarioCatalog& catalog, const std::string& field);
/// The same shape back (the base by name when it is a built-in left unchanged;
/// held_out_seed the effective one).
json EnsembleToJson(const ScenarioEnsemble& e);
const char* EnsembleAggregateName(EnsembleAggregate a);

/// One entry of a job's `ensembles`: {index, base, samples, seed,
/// held_out_seed, metric, best, baseline, held_out: {best, baseline} | null},
/// each distribution {axes: [{axis, min, median, p90, max} x3], cost: {min,
/// median, p90, max}, worst_index, aggregate, diverged}.
json EnsembleReportToJson(const EnsembleReport& r, size_t index);

}  // namespace vt
