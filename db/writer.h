#pragma once
/// Where a component's writes go, so that the same code (a tuning job, a
/// comparison) writes through the one writer path wherever it runs:
/// - Direct(database): a command that owns its connection (`vesseltune tune
///   --db`) writes on it, on the calling thread.
/// - Queued(pool): the server's writes go to the pool's one writer thread
///   (db/write_queue.h): no two threads of the process ever contend for
///   SQLite's write lock, so none waits on the busy timeout or fails "locked".
/// Write(job) returns once the job's writes are committed, as one transaction
/// (a savepoint of the writer's batch when queued), and rethrows what it threw.
/// Reads go to Read(): the calling thread's own connection, which sees every
/// write that returned.
///
/// A job runs on the writer's thread: it must only write (compute and encode
/// before, on the caller's thread) and must never call Write itself.
#include <cstddef>
#include <functional>

namespace db {

class Database;
class DatabasePool;

class Writer {
 public:
  static Writer Direct(Database& database) { return Writer(&database, nullptr); }
  static Writer Queued(DatabasePool& pool) { return Writer(nullptr, &pool); }

  /// `bytes`: about what the job writes (the queue closes a batch once it holds
  /// enough). `alone`: the job opens its own transactions (never batched).
  void Write(const std::function<void(Database&)>& job, size_t bytes = 0, bool alone = false) const;
  Database& Read() const;

 private:
  Writer(Database* direct, DatabasePool* pool) : direct_(direct), pool_(pool) {}
  Database* direct_;
  DatabasePool* pool_;
};

}  // namespace db
