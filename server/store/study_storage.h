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
