#pragma once
/// The one writer of a process's database file: a thread with its own
/// connection that takes write jobs from a queue in arrival order and commits
/// those waiting together in one transaction (each job in a SAVEPOINT of its
/// own, so one failing job leaves the others' writes in). Callers block until
/// their job is committed and get its exception back.
///
/// Why a queue rather than every thread's BEGIN IMMEDIATE under the busy
/// timeout: SQLite's busy handler polls with growing sleeps and no order, so
/// under 16 or more concurrent writers some of them starve past the timeout
/// ("database is locked") while the lock changes hands. A FIFO queue waits in
/// order and never polls; batching makes one commit (and one checkpoint) serve
/// many runs.
///
/// Checkpoint policy (docs/storage.md): the writer connection does not
/// auto-checkpoint. After a commit, once the batch's callers are released,
/// it runs a PASSIVE checkpoint (never waits for anyone) when the WAL holds
/// at least checkpoint_bytes (at most wal_limit_bytes / 2); only when the
/// -wal file is still larger than wal_limit_bytes, a TRUNCATE checkpoint that
/// waits at most wal_truncate_wait_ms for the readers still reading the WAL
/// (skipped, and tried after the next commit, when they last longer).
/// journal_size_limit truncates the file when the WAL restarts. The next
/// batch starts after the checkpoint, so the bound is the same as with a
/// checkpoint before the callers return.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace db {

class Database;
struct OpenOptions;

struct WriteQueueStats {
  int64_t batches{0};
  int64_t jobs{0};
  int64_t passive_checkpoints{0};   ///< PASSIVE checkpoints run (the WAL held checkpoint_bytes)
  int64_t truncate_checkpoints{0};  ///< TRUNCATE checkpoints that emptied the WAL
  int64_t truncate_skipped{0};      ///< TRUNCATE checkpoints skipped because a reader held the WAL
  double max_wait_ms{0};            ///< the longest a Run took from queued to committed
};

class WriteQueue {
 public:
  WriteQueue(std::string path, const OpenOptions& options);
  /// Finishes the jobs already queued, then stops the thread.
  ~WriteQueue();
  WriteQueue(const WriteQueue&) = delete;
  WriteQueue& operator=(const WriteQueue&) = delete;

  /// Runs `job` on the writer's connection and returns once it is committed;
  /// rethrows what the job threw (its writes rolled back). `bytes` is about
  /// what the job writes: a batch is closed once it holds batch_bytes.
  /// `alone`: the job opens its own transactions (it must not be batched, e.g.
  /// a delete that recovers from a full disk between two attempts).
  void Run(std::function<void(Database&)> job, size_t bytes = 0, bool alone = false);

  WriteQueueStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace db
