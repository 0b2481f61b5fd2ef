#include "server/store/study_storage.h"

#include <cstdio>

#include "db/sqlite.h"
#include "server/codec/json_io.h"
#include "server/store/run_storage.h"

namespace vt {

StoredStudy StoreStudy(db::Database& database, const std::vector<StudyRun>& runs, const std::string& label) {
  StoredStudy out;
  // The runs and their comparison are stored together or not at all.
  db::Transaction tx(database.connection());
  json spec = json::array();
  for (const StudyRun& r : runs) {
    out.run_ids.push_back(StoreSimulation(database, r.scenario, r.config, r.result, {label}, label));
    spec.push_back({{"scenario", r.scenario.name}, {"controller", r.config.name}});
  }
  out.comparison_id = database.InsertComparison(label, spec.dump(), out.run_ids);
  tx.Commit();
  return out;
}

void PrintStoredStudy(const StoredStudy& stored, const std::string& path) {
  std::string ids;
  for (int64_t id : stored.run_ids) ids += (ids.empty() ? "" : ", ") + std::to_string(id);
  std::printf("stored runs %s (comparison %lld) in %s\n", ids.c_str(), static_cast<long long>(stored.comparison_id),
              path.c_str());
}

}  // namespace vt
