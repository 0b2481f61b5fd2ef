#pragma once
/// A stored tuning job and its evaluations as JSON: the bodies of
/// GET /api/tunings[/{id}[/evaluations]], which `vesseltune tunings list|show`
/// prints too.
#include "db/database.h"
#include "server/codec/json_io.h"

namespace vt {

/// {id, label, status, error, spec, created_at, started_at, finished_at,
/// updated_at, elapsed_s, evaluations, best, result, ensembles, pareto, links}; elapsed_s of a
/// job still running counts to now.
json TuningJobToJson(const db::JobRow& job);

/// {index, params, objective, metrics, run_id, created_at}.
json StoredEvaluationToJson(const db::EvaluationRow& e);

}  // namespace vt
