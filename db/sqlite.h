#pragma once
/// A thin RAII layer over the SQLite C API (the habits of SQLiteCpp):
/// - Connection owns one sqlite3* and a cache of prepared statements keyed by
///   their SQL text, so each statement is compiled once per connection.
/// - Statement binds parameters by position (never string-built SQL with user
///   data) and is reset when the Query handle that borrowed it goes away, so no
///   read snapshot stays open by accident.
/// - Transaction begins in its constructor and rolls back in its destructor
///   unless Commit() was called; nested transactions become SAVEPOINTs.
/// A Connection is used by one thread at a time (one connection per thread).
#include <sqlite3.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>

#include "errors.h"

namespace db {

class Statement {
 public:
  Statement(sqlite3* db, std::string_view sql);
  ~Statement();
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  // Parameters are 1-based like SQLite's.
  void Bind(int index, int64_t value);
  void Bind(int index, int value) { Bind(index, static_cast<int64_t>(value)); }
  void Bind(int index, double value);
  void Bind(int index, std::string_view text);
  void Bind(int index, const char* text) { Bind(index, std::string_view(text)); }
  void Bind(int index, std::nullopt_t);
  void BindBlob(int index, const void* data, size_t bytes);
  template <class T>
  void Bind(int index, const std::optional<T>& v) {
    if (v) Bind(index, *v); else Bind(index, std::nullopt);
  }

  /// true while a row is available; false when done. Throws Error otherwise.
  bool Step();
  /// Runs a statement that returns no rows.
  void Run();
  void Reset();

  // Columns are 0-based like SQLite's.
  bool IsNull(int col) const;
  int64_t Int(int col) const;
  double Double(int col) const;
  std::string Text(int col) const;
  /// The column's text without a copy: valid until the next Step or Reset.
  std::string_view TextView(int col) const;

  sqlite3_stmt* handle() const { return stmt_; }

 private:
  sqlite3_stmt* stmt_{nullptr};
  sqlite3* db_;
};

/// A cached statement borrowed for one use: reset (bindings cleared) on return.
class Query {
 public:
  explicit Query(Statement& s) : s_(&s) {}
  ~Query() { s_->Reset(); }
  Query(const Query&) = delete;
  Query& operator=(const Query&) = delete;
  Statement* operator->() const { return s_; }
  Statement& operator*() const { return *s_; }

 private:
  Statement* s_;
};

class Connection {
 public:
  /// Opens (creating if needed) the file; sets the busy timeout.
  Connection(const std::string& path, int busy_timeout_ms);
  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  /// The cached statement for this SQL, compiled on first use.
  Query Prepare(std::string_view sql);
  /// Runs one or more statements without parameters (schema, PRAGMAs).
  void Exec(std::string_view sql);
  /// A PRAGMA or other single-value query.
  int64_t QueryInt(std::string_view sql);
  std::string QueryText(std::string_view sql);
  int64_t LastInsertId() const;
  int Changes() const;
  /// Runs a statement whose one parameter is `id` (a delete by key); returns the rows changed.
  int RunForId(std::string_view sql, int64_t id);
  sqlite3* handle() const { return db_; }

 private:
  // Looked up by string_view without building a std::string key (a read
  // prepares a few statements per request).
  struct SqlHash {
    using is_transparent = void;
    size_t operator()(std::string_view sql) const { return std::hash<std::string_view>{}(sql); }
  };
  sqlite3* db_{nullptr};
  std::unordered_map<std::string, std::unique_ptr<Statement>, SqlHash, std::equal_to<>> cache_;
};

class Transaction {
 public:
  /// kWrite: BEGIN IMMEDIATE (takes the write lock up front, so a busy wait
  /// happens here under the busy timeout rather than as a failed upgrade
  /// later). kRead: BEGIN DEFERRED, one consistent snapshot for several
  /// SELECTs (a run and its series). A SAVEPOINT when a transaction is already
  /// open on the connection.
  enum Mode { kWrite, kRead };
  explicit Transaction(Connection& c, Mode mode = kWrite);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void Commit();

 private:
  Connection& c_;
  bool nested_{false};
  bool done_{false};
};

/// Throws Error with SQLite's message when rc is not SQLITE_OK/ROW/DONE.
void Check(sqlite3* db, int rc, std::string_view what);

}  // namespace db
