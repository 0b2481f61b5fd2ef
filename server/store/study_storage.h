#pragma once
/// Stores what compare and reproduce ran: every run with its whole record (one
/// transaction each, through StoreSimulation) and, for a set of runs, one
/// comparison row naming them, so the dashboard can reopen it as it was.
#include <string>
#include <vector>

#include "db/database.h"
#include "server/study/study_runner.h"

namespace vt {

struct StoredStudy {
  std::vector<int64_t> run_ids;  ///< in the order of the runs
  int64_t comparison_id{0};
};

StoredStudy StoreStudy(db::Database& database, const std::vector<StudyRun>& runs, const std::string& label);

/// "stored runs 1, 2, 3 (comparison 4) in PATH" on stdout.
void PrintStoredStudy(const StoredStudy& stored, const std::string& path);

}  // namespace vt
