#include "server/store/tuning_store.h"

#include "server/codec/tuning_json.h"

namespace vt {

db::NewEvaluation EvaluationRow(const EvaluationRecord& e) {
  db::NewEvaluation row;
  row.index = e.index;
  row.params_json = json(e.params).dump();
  row.objective = e.objective;
  row.metrics_json = EvaluationToJson(e).dump();
  return row;
}

void LoadPriorEvaluations(db::Database& database, const db::JobRow& job, TuneControl& control) {
  for (const db::EvaluationRow& row : database.AllEvaluations(job.id)) {
    EvaluationRecord e = EvaluationFromJson(json::parse(row.metrics_json));
    e.index = row.index;
    e.objective = row.objective;
    control.prior.push_back(std::move(e));
  }
  if (!job.result_json.empty()) {
    const json r = json::parse(job.result_json);
    if (r.contains("baseline")) control.prior_baseline = EvaluationFromJson(r["baseline"]);
  }
  // Compute time of the earlier attempts (the gap while the job lay dead is not counted).
  if (control.prior_baseline) control.prior_seconds = control.prior_baseline->seconds;
  for (const EvaluationRecord& e : control.prior) control.prior_seconds += e.seconds;
}

}  // namespace vt
