#pragma once
/// Online backup and restore of a vesseltune database with SQLite's backup API.
///
/// Backup copies the whole file in one backup step, which holds one read
/// transaction on the source: the copy is the database as it was when the step
/// began (every write committed before it, none after), while the server keeps
/// writing (WAL: readers never block writers). The copy is written beside
/// `out` and renamed over it only when complete, so `out` is never a torn file.
///
/// Restore checks the backup (PRAGMA quick_check, schema not newer than this
/// build) and copies it into the target through the same API, which takes the
/// target's write lock and handles its WAL; stop the server first, since its
/// running jobs would not match the restored file.
#include <cstdint>
#include <string>

namespace db {

struct BackupResult {
  int64_t pages{0};
  int64_t page_size{0};
  double seconds{0};
};

/// Throws Error when `source` is missing or unreadable or `out` cannot be written.
BackupResult Backup(const std::string& source, const std::string& out);

/// Throws Error when `backup` is missing, damaged or from a newer schema (the
/// target is then left untouched).
BackupResult Restore(const std::string& backup, const std::string& target);

}  // namespace db
