#include "server/store/study_storage.h"

#include <cstdio>

#include "db/series_codec.h"
#include "db/series_spool.h"
#include "db/sqlite.h"
#include "server/codec/json_io.h"
#include "server/store/run_storage.h"
#include "server/study/comparison.h"

namespace vt {
namespace {

PreparedStudy Prepare(const std::vector<StudyRun>& runs, const std::string& label,
                      const std::vector<std::string>& tags, const json& spec, db::SeriesEncoding encoding,
                      const std::vector<const db::SeriesSpool*>& spooled = {}) {
  PreparedStudy out;
  out.label = label;
  out.spec_json = spec.dump();
  out.rows.reserve(runs.size());
  out.encoded.resize(runs.size());
  for (size_t i = 0; i < runs.size(); ++i) {
    const StudyRun& r = runs[i];
    out.rows.push_back(MakeNewRun(r.scenario, r.config, r.result, tags, label));
    out.rows[i].series_encoding = encoding;
    if (i < spooled.size() && spooled[i] != nullptr) {
      out.rows[i].spooled = spooled[i];
      out.bytes += spooled[i]->bytes();
      continue;
    }
    out.encoded[i] = db::EncodeSeries(out.rows[i].series, encoding);
    out.rows[i].encoded = &out.encoded[i];
    out.bytes += out.encoded[i].bytes();
  }
  return out;
}

}  // namespace

PreparedStudy PrepareComparison(const std::vector<StudyRun>& runs, const std::string& label,
                                const std::vector<std::string>& tags, db::SeriesEncoding encoding,
                                const std::vector<const db::SeriesSpool*>& spooled) {
  return Prepare(runs, label, tags, ComparisonSpecJson(runs), encoding, spooled);
}

StoredStudy StorePrepared(db::Database& database, const PreparedStudy& study) {
  StoredStudy out;
  db::Transaction tx(database.connection());
  for (const db::NewRun& row : study.rows) out.run_ids.push_back(database.InsertRun(row));
  out.comparison_id = database.InsertComparison(study.label, study.spec_json, out.run_ids);
  tx.Commit();
  return out;
}

StoredStudy StoreComparison(db::Database& database, const std::vector<StudyRun>& runs, const std::string& label,
                            const std::vector<std::string>& tags, db::SeriesEncoding encoding) {
  return StorePrepared(database, PrepareComparison(runs, label, tags, encoding));
}

StoredStudy StoreStudy(db::Database& database, const std::vector<StudyRun>& runs, const std::string& label) {
  json spec = json::array();
  for (const StudyRun& r : runs) spec.push_back({{"scenario", r.scenario.name}, {"controller", r.config.name}});
  return StorePrepared(database, Prepare(runs, label, {label}, spec, db::SeriesEncoding::kZstdFloat64));
}

void PrintStoredStudy(const StoredStudy& stored, const std::string& path) {
  std::string ids;
  for (int64_t id : stored.run_ids) ids += (ids.empty() ? "" : ", ") + std::to_string(id);
  std::printf("stored runs %s (comparison %lld) in %s\n", ids.c_str(), static_cast<long long>(stored.comparison_id),
              path.c_str());
}

}  // namespace vt
