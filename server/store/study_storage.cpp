#include "server/store/study_storage.h"

#include <cstdio>

#include "db/sqlite.h"
#include "server/codec/json_io.h"
#include "server/store/run_storage.h"
#include "server/study/comparison.h"

namespace vt {
namespace {

StoredStudy StoreTogether(db::Database& database, const std::vector<StudyRun>& runs, const std::string& label,
                          const std::vector<std::string>& tags, const json& spec,
                          db::SeriesEncoding encoding = db::SeriesEncoding::kZstdFloat64) {
  StoredStudy out;
  // The simulations ran before: the write lock is held only for the writes.
  db::Transaction tx(database.connection());
  for (const StudyRun& r : runs) {
    out.run_ids.push_back(StoreSimulation(database, r.scenario, r.config, r.result, tags, label, encoding));
  }
  out.comparison_id = database.InsertComparison(label, spec.dump(), out.run_ids);
  tx.Commit();
  return out;
}

}  // namespace

StoredStudy StoreComparison(db::Database& database, const std::vector<StudyRun>& runs, const std::string& label,
                            const std::vector<std::string>& tags, db::SeriesEncoding encoding) {
  return StoreTogether(database, runs, label, tags, ComparisonSpecJson(runs), encoding);
}

StoredStudy StoreStudy(db::Database& database, const std::vector<StudyRun>& runs, const std::string& label) {
  json spec = json::array();
  for (const StudyRun& r : runs) spec.push_back({{"scenario", r.scenario.name}, {"controller", r.config.name}});
  return StoreTogether(database, runs, label, {label}, spec);
}

void PrintStoredStudy(const StoredStudy& stored, const std::string& path) {
  std::string ids;
  for (int64_t id : stored.run_ids) ids += (ids.empty() ? "" : ", ") + std::to_string(id);
  std::printf("stored runs %s (comparison %lld) in %s\n", ids.c_str(), static_cast<long long>(stored.comparison_id),
              path.c_str());
}

}  // namespace vt
