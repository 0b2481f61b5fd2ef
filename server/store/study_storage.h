#pragma once
/// Stores what compare and reproduce ran: every run with its whole record and,
/// for the set of runs, one comparison row naming them, so the dashboard can
/// reopen it as it was. The runs and their comparison are one transaction: a
/// failure halfway (the disk, a kill) leaves neither.
#include <string>
#include <vector>

#include "db/database.h"
#include "server/study/study_runner.h"

namespace vt {

struct StoredStudy {
  std::vector<int64_t> run_ids;  ///< in the order of the runs
  int64_t comparison_id{0};
};

/// A study's rows ready to write: every run's row with its series encoded,
/// and the comparison's spec. Built on the caller's thread (the encoding is
/// most of the cost), so that the server's writer thread only writes it.
/// The rows view into the runs' records, which must outlive it.
struct PreparedStudy {
  PreparedStudy() = default;
  PreparedStudy(PreparedStudy&&) = default;  // moving keeps the rows' pointers to `encoded` valid
  PreparedStudy& operator=(PreparedStudy&&) = default;
  PreparedStudy(const PreparedStudy&) = delete;
  PreparedStudy& operator=(const PreparedStudy&) = delete;

  std::vector<db::NewRun> rows;
  std::vector<db::EncodedSeries> encoded;  ///< rows[i].encoded points at encoded[i]
  std::string label;
  std::string spec_json;
  size_t bytes{0};  ///< the encoded series, for the writer's batching
};

/// The rows of a comparison (what StoreComparison stores). With `spooled`
/// (one per run), each run's series is the record that was spooled as it ran.
PreparedStudy PrepareComparison(const std::vector<StudyRun>& runs, const std::string& label,
                                const std::vector<std::string>& tags,
                                db::SeriesEncoding encoding = db::SeriesEncoding::kZstdFloat64,
                                const std::vector<const db::SeriesSpool*>& spooled = {});

/// Writes the prepared runs and their comparison row in one transaction (a
/// savepoint when the caller, e.g. the writer queue, has one open).
StoredStudy StorePrepared(db::Database& database, const PreparedStudy& study);

/// A comparison of controllers on one scenario (`vesseltune compare --db`,
/// POST /api/compare): its spec is ComparisonSpecJson(runs), every run tagged `tags`.
StoredStudy StoreComparison(db::Database& database, const std::vector<StudyRun>& runs, const std::string& label,
                            const std::vector<std::string>& tags,
                            db::SeriesEncoding encoding = db::SeriesEncoding::kZstdFloat64);

/// Runs on several scenarios (`vesseltune reproduce --db`): the spec lists
/// [{"scenario", "controller"}...], every run tagged with the label.
StoredStudy StoreStudy(db::Database& database, const std::vector<StudyRun>& runs, const std::string& label);

/// "stored runs 1, 2, 3 (comparison 4) in PATH" on stdout.
void PrintStoredStudy(const StoredStudy& stored, const std::string& path);

}  // namespace vt
