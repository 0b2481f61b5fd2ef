#pragma once
/// Space kept beside the database file (`PATH-reserve`, 4 MiB) so that runs can
/// still be deleted on a full disk: a delete must first write to the WAL, and
/// on a full disk SQLite has no room for that. When a delete fails with
/// SQLITE_FULL the reserve is released and the delete retried; the reserve is
/// made again on the next open or delete that finds the space.
#include <string>

namespace db {

/// Makes the reserve if it is missing and the space is there; never throws.
void EnsureDiskReserve(const std::string& db_path);

/// Removes the reserve; false when there was none to remove.
bool ReleaseDiskReserve(const std::string& db_path);

}  // namespace db
