#include "sqlite.h"

namespace db {

void Check(sqlite3* db, int rc, std::string_view what) {
  if (rc == SQLITE_OK || rc == SQLITE_ROW || rc == SQLITE_DONE) return;
  std::string message = std::string(what) + ": " + (db ? sqlite3_errmsg(db) : sqlite3_errstr(rc));
  throw Error(rc, message);
}

SchemaTooNewError::SchemaTooNewError(int found, int known)
    : Error(SQLITE_ERROR, "database schema version " + std::to_string(found) +
                              " is newer than this build of vesseltune knows (" + std::to_string(known) +
                              "); the file was not changed: use a newer vesseltune"),
      found_(found),
      known_(known) {}

Statement::Statement(sqlite3* db, std::string_view sql) : db_(db) {
  Check(db, sqlite3_prepare_v3(db, sql.data(), static_cast<int>(sql.size()), SQLITE_PREPARE_PERSISTENT, &stmt_,
                               nullptr),
        "prepare");
}

Statement::~Statement() { sqlite3_finalize(stmt_); }

void Statement::Bind(int index, int64_t value) { Check(db_, sqlite3_bind_int64(stmt_, index, value), "bind"); }
void Statement::Bind(int index, double value) { Check(db_, sqlite3_bind_double(stmt_, index, value), "bind"); }
void Statement::Bind(int index, std::string_view text) {
  Check(db_, sqlite3_bind_text64(stmt_, index, text.data(), text.size(), SQLITE_TRANSIENT, SQLITE_UTF8), "bind");
}
void Statement::Bind(int index, std::nullopt_t) { Check(db_, sqlite3_bind_null(stmt_, index), "bind"); }
void Statement::BindBlob(int index, const void* data, size_t bytes) {
  // SQLITE_STATIC: the caller's buffer outlives the Step that reads it, which
  // saves one copy of every series blob.
  Check(db_, sqlite3_bind_blob64(stmt_, index, bytes ? data : "", bytes, SQLITE_STATIC), "bind");
}

bool Statement::Step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  Check(db_, rc, std::string("step (") + sqlite3_sql(stmt_) + ")");
  return false;
}

void Statement::Run() {
  while (Step()) {
  }
}

void Statement::Reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

bool Statement::IsNull(int col) const { return sqlite3_column_type(stmt_, col) == SQLITE_NULL; }
int64_t Statement::Int(int col) const { return sqlite3_column_int64(stmt_, col); }
double Statement::Double(int col) const { return sqlite3_column_double(stmt_, col); }
std::string Statement::Text(int col) const {
  const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, col));
  return p ? std::string(p, static_cast<size_t>(sqlite3_column_bytes(stmt_, col))) : std::string();
}

std::string_view Statement::TextView(int col) const {
  const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, col));
  return p ? std::string_view(p, static_cast<size_t>(sqlite3_column_bytes(stmt_, col))) : std::string_view();
}

Connection::Connection(const std::string& path, int busy_timeout_ms) {
  const int rc = sqlite3_open_v2(path.c_str(), &db_,
                                 SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX, nullptr);
  if (rc != SQLITE_OK) {
    const std::string message = "cannot open database '" + path + "': " +
                                (db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc));
    sqlite3_close_v2(db_);
    throw Error(rc, message);
  }
  sqlite3_extended_result_codes(db_, 1);
  sqlite3_busy_timeout(db_, busy_timeout_ms);
}

Connection::~Connection() {
  cache_.clear();  // statements must be finalized before the close
  sqlite3_close_v2(db_);
}

Query Connection::Prepare(std::string_view sql) {
  auto it = cache_.find(sql);
  if (it == cache_.end()) {
    it = cache_.emplace(std::string(sql), std::make_unique<Statement>(db_, sql)).first;
  }
  return Query(*it->second);
}

void Connection::Exec(std::string_view sql) {
  char* err = nullptr;
  const int rc = sqlite3_exec(db_, std::string(sql).c_str(), nullptr, nullptr, &err);
  if (rc != SQLITE_OK) {
    const std::string message = err ? err : sqlite3_errstr(rc);
    sqlite3_free(err);
    throw Error(rc, "exec: " + message);
  }
}

int64_t Connection::QueryInt(std::string_view sql) {
  Statement s(db_, sql);
  return s.Step() ? s.Int(0) : 0;
}

std::string Connection::QueryText(std::string_view sql) {
  Statement s(db_, sql);
  return s.Step() ? s.Text(0) : std::string();
}

int64_t Connection::LastInsertId() const { return sqlite3_last_insert_rowid(db_); }
int Connection::Changes() const { return sqlite3_changes(db_); }

int Connection::RunForId(std::string_view sql, int64_t id) {
  auto q = Prepare(sql);
  q->Bind(1, id);
  q->Run();
  return Changes();
}

Transaction::Transaction(Connection& c, Mode mode) : c_(c), nested_(sqlite3_get_autocommit(c.handle()) == 0) {
  if (nested_) {
    c_.Prepare("SAVEPOINT nested")->Run();
  } else {
    c_.Prepare(mode == kWrite ? "BEGIN IMMEDIATE" : "BEGIN DEFERRED")->Run();
  }
}

Transaction::~Transaction() {
  if (done_) return;
  // Never throws: a failed rollback leaves SQLite to roll back on close.
  if (nested_) {
    sqlite3_exec(c_.handle(), "ROLLBACK TO nested; RELEASE nested", nullptr, nullptr, nullptr);
  } else if (sqlite3_get_autocommit(c_.handle()) == 0) {
    sqlite3_exec(c_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
  }
}

void Transaction::Commit() {
  c_.Prepare(nested_ ? "RELEASE nested" : "COMMIT")->Run();
  done_ = true;
}

}  // namespace db
