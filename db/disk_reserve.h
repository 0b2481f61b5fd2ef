#pragma once
/// Space kept beside the database file (`PATH-reserve`, 4 MiB) so that runs can
/// still be deleted on a full disk: a delete must first write to the WAL, and
/// on a full disk SQLite has no room for that. When a delete fails with
/// SQLITE_FULL the reserve is released and the delete retried (so is a tuning
/// job's status, so that a job stopped by the full disk says so); the reserve
/// is made again on the next open, delete or status change that finds the space.
#include <string>

#include "errors.h"

namespace db {

/// Makes the reserve if it is missing and the space is there; never throws.
void EnsureDiskReserve(const std::string& db_path);

/// Removes the reserve; false when there was none to remove.
bool ReleaseDiskReserve(const std::string& db_path);

/// SQLITE_FULL (any extended form): the disk or the file's quota is full.
bool IsDiskFull(int sqlite_code);

/// Runs `write`; when it fails on a full disk, releases the reserve, runs it
/// once more and makes the reserve again: for the writes that must work on a
/// full disk (a delete, which frees space; a job's status).
template <typename Write>
auto WithDiskReserve(const std::string& db_path, Write write) -> decltype(write()) {
  try {
    return write();
  } catch (const Error& e) {
    if (!IsDiskFull(e.code()) || !ReleaseDiskReserve(db_path)) throw;
  }
  auto result = write();
  EnsureDiskReserve(db_path);
  return result;
}

}  // namespace db
