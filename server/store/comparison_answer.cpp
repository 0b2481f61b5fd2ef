#include "server/store/comparison_answer.h"

#include "server/codec/compare_json.h"
#include "server/study/comparison.h"

namespace vt {

json ComparisonAnswerJson(db::Database& database, const db::ComparisonRow& row) {
  std::vector<ComparedRun> runs;
  std::vector<Metrics> metrics;
  for (int64_t id : row.run_ids) {
    if (auto run = database.GetRun(id)) {
      metrics.push_back(MetricsFromJson(json::parse(run->metrics_json)));
      runs.push_back({run->id, run->controller, run->status, run->itae, run->itae_sum, std::move(run->metrics_json), {}});
    }
  }
  const std::vector<json> ratios = RatiosToBestJson(metrics);
  for (size_t i = 0; i < runs.size(); ++i) runs[i].ratio_to_best = ratios[i];
  return ComparisonJson(row.id, db::FormatTimeMs(row.created_at_ms), row.label, row.spec_json, runs);
}

}  // namespace vt
