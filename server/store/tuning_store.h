#pragma once
/// A tuning job's evaluations to and from the database, the same for
/// `vesseltune tune` and the server's jobs: the row an evaluation is stored
/// as, and the stored ones in the form the tuner's replay takes
/// (TuneControl::prior) for `tune --resume` and POST /api/tunings/{id}/resume.
#include "db/database.h"
#include "tuning/tuner.h"

namespace vt {

/// params and objective as columns, the whole record (EvaluationToJson) as metrics.
db::NewEvaluation EvaluationRow(const EvaluationRecord& e);

void LoadPriorEvaluations(db::Database& database, const db::JobRow& job, TuneControl& control);

}  // namespace vt
