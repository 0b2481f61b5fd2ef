#include "server/store/tuning_job_json.h"

#include <chrono>

namespace vt {
namespace {

json ParsedOrNull(const std::string& text) {
  if (text.empty()) return nullptr;
  json j = json::parse(text, nullptr, false);
  return j.is_discarded() ? json() : j;
}

int64_t NowMs() {
  using namespace std::chrono;
  return duration_cast<milliseconds>(system_clock::now().time_since_epoch()).count();
}

}  // namespace

json TuningJobToJson(const db::JobRow& job) {
  const std::string self = "/api/tunings/" + std::to_string(job.id);
  json best = nullptr;
  if (job.best_objective) {
    best = {{"objective", *job.best_objective},
            {"params", ParsedOrNull(job.best_params_json)},
            {"index", job.best_index ? json(*job.best_index) : json()},
            {"run_id", job.best_run_id ? json(*job.best_run_id) : json()}};
  }
  const auto time_or_null = [](const std::optional<int64_t>& ms) { return ms ? json(db::FormatTimeMs(*ms)) : json(); };
  double elapsed = 0.0;
  if (job.started_at_ms) elapsed = static_cast<double>(job.finished_at_ms.value_or(NowMs()) - *job.started_at_ms) / 1e3;
  const json result = ParsedOrNull(job.result_json);
  return {{"id", job.id},
          {"label", job.label},
          {"status", std::string(db::ToString(job.status))},
          {"error", job.error.empty() ? json() : json(job.error)},
          {"spec", ParsedOrNull(job.spec_json)},
          {"created_at", db::FormatTimeMs(job.created_at_ms)},
          {"started_at", time_or_null(job.started_at_ms)},
          {"finished_at", time_or_null(job.finished_at_ms)},
          {"updated_at", db::FormatTimeMs(job.updated_at_ms)},
          {"elapsed_s", elapsed},
          {"evaluations", job.evaluations},
          {"best", best},
          {"result", result},
          // The result's ensemble reports and Pareto front beside the rest, so a
          // job view reads them without digging ([] until the job has them).
          {"ensembles", result.is_object() && result.contains("ensembles") ? result["ensembles"] : json::array()},
          {"pareto", result.is_object() && result.contains("pareto") ? result["pareto"] : json::array()},
          {"links",
           {{"self", self}, {"evaluations", self + "/evaluations"}, {"events", self + "/events"},
            {"cancel", self + "/cancel"}, {"resume", self + "/resume"}}}};
}

json StoredEvaluationToJson(const db::EvaluationRow& e) {
  return {{"index", e.index},
          {"params", ParsedOrNull(e.params_json)},
          {"objective", e.objective},
          {"metrics", ParsedOrNull(e.metrics_json)},
          {"run_id", e.run_id ? json(*e.run_id) : json()},
          {"created_at", db::FormatTimeMs(e.created_at_ms)}};
}

}  // namespace vt
