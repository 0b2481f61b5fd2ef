#include "backup.h"

#include <sqlite3.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "database.h"
#include "errors.h"
#include "sqlite.h"

namespace db {
namespace {

Connection OpenExisting(const std::string& path, const char* role) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw Error(SQLITE_CANTOPEN, std::string(role) + " '" + path + "' does not exist or is not a file");
  }
  return Connection(path, 5000);
}

/// Copies every page of `from` into `to` in one step (one consistent snapshot of `from`).
BackupResult CopyAll(Connection& from, Connection& to, const std::string& what) {
  const auto start = std::chrono::steady_clock::now();
  sqlite3_backup* b = sqlite3_backup_init(to.handle(), "main", from.handle(), "main");
  if (b == nullptr) throw Error(sqlite3_errcode(to.handle()), what + ": " + sqlite3_errmsg(to.handle()));
  int rc;
  // BUSY/LOCKED: another connection holds a lock the step needs for a moment; the
  // busy timeout does not apply inside sqlite3_backup_step, so wait and retry.
  for (int attempt = 0; (rc = sqlite3_backup_step(b, -1)) == SQLITE_BUSY || rc == SQLITE_LOCKED; ++attempt) {
    if (attempt == 500) break;
    sqlite3_sleep(10);
  }
  BackupResult r;
  r.pages = sqlite3_backup_pagecount(b);
  const int finish = sqlite3_backup_finish(b);
  if (rc != SQLITE_DONE) throw Error(rc, what + ": " + sqlite3_errstr(rc));
  Check(to.handle(), finish, what.c_str());
  r.page_size = to.QueryInt("PRAGMA page_size");
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace

BackupResult Backup(const std::string& source, const std::string& out) {
  Connection from = OpenExisting(source, "database");
  const std::string partial = out + ".partial";
  std::filesystem::remove(partial);
  BackupResult r;
  {
    Connection to(partial, 5000);
    r = CopyAll(from, to, "backup to '" + out + "'");
    // The copy carries the source's WAL flag: fold it into one self-contained file.
    to.Exec("PRAGMA journal_mode=DELETE");
  }
  std::error_code ec;
  std::filesystem::rename(partial, out, ec);
  if (ec) throw Error(SQLITE_CANTOPEN, "cannot move the backup to '" + out + "': " + ec.message());
  return r;
}

BackupResult Restore(const std::string& backup, const std::string& target) {
  Connection from = OpenExisting(backup, "backup");
  std::string check;
  int64_t version = 0;
  try {
    check = from.QueryText("PRAGMA quick_check");
    version = from.QueryInt("PRAGMA user_version");
  } catch (const Error& e) {
    throw Error(e.code(), "backup '" + backup + "' is not a readable database: " + e.what());
  }
  if (check != "ok") throw Error(SQLITE_CORRUPT, "backup '" + backup + "' is damaged: " + check);
  if (version > kSchemaVersion) throw SchemaTooNewError(static_cast<int>(version), kSchemaVersion);
  Connection to(target, 5000);
  // The backup API cannot change the page size of a database in WAL mode
  // (SQLITE_READONLY), and a backup made before the 64 KiB default, or by
  // another tool, has another one: take the target out of WAL first (the
  // server turns WAL on again when it opens the file). That needs the file to
  // itself, so a server still running on it fails the restore here.
  const std::string mode = to.QueryText("PRAGMA journal_mode=DELETE");
  if (mode != "delete") {
    throw Error(SQLITE_BUSY, "restore into '" + target + "': the database is in use (journal mode " + mode +
                                 "): stop the server first");
  }
  return CopyAll(from, to, "restore into '" + target + "'");
}

}  // namespace db
