#pragma once
/// Whether a database file is damaged: SQLite's own checks, and the result
/// codes that mean the file (not the request) is at fault.
#include <string>
#include <vector>

namespace db {

class Connection;

/// SQLITE_CORRUPT or SQLITE_NOTADB (any extended form): the file is damaged,
/// and retrying will not help; a backup must be restored.
bool IsCorruption(int sqlite_code);

/// The problems PRAGMA quick_check (`thorough` false: no index contents, a
/// fraction of the time) or integrity_check (`thorough`) reports, at most 100;
/// empty when the file is sound. A file too damaged to be read at all reports
/// the error as its one problem.
std::vector<std::string> CheckIntegrity(Connection& conn, bool thorough);

}  // namespace db
