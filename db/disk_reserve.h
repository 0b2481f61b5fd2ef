#pragma once
/// Space kept beside the database file (`PATH-reserve`, 4 MiB) so that runs can
/// still be deleted on a full disk: a delete must first write to the WAL, and
/// on a full disk SQLite has no room for that. When a delete fails with
/// SQLITE_FULL the reserve is released and the delete retried (so is a tuning
/// job's status, so that a job stopped by the full disk says so); the reserve
/// is made again on the next open, delete or status change that finds the space.
#include <string>

namespace db {

/// Makes the reserve if it is missing and the space is there; never throws.
void EnsureDiskReserve(const std::string& db_path);

/// Removes the reserve; false when there was none to remove.
bool ReleaseDiskReserve(const std::string& db_path);

/// SQLITE_FULL (any extended form): the disk or the file's quota is full.
bool IsDiskFull(int sqlite_code);

}  // namespace db
