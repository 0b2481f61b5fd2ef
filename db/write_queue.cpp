#include "write_queue.h"

#include <sqlite3.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <future>
#include <mutex>
#include <thread>
#include <vector>

#include "database.h"

namespace db {
namespace {

struct Item {
  std::function<void(Database&)> job;
  size_t bytes{0};
  bool alone{false};
  std::promise<void> done;
};

// SQLite calls this after every commit with the frames now in the WAL (since
// it last restarted): what a checkpoint would have to copy.
int OnCommit(void* frames, sqlite3*, const char*, int n) {
  *static_cast<int*>(frames) = n;
  return SQLITE_OK;
}

int64_t FileSize(const std::string& path) {
  std::error_code ec;
  const auto n = std::filesystem::file_size(path, ec);
  return ec ? 0 : static_cast<int64_t>(n);
}

}  // namespace

struct WriteQueue::Impl {
  std::string path;
  OpenOptions options;
  std::mutex mutex;
  std::condition_variable wake;
  std::deque<std::unique_ptr<Item>> queue;
  bool stopping{false};
  WriteQueueStats stats;
  std::exception_ptr open_error;  // set when the writer's connection could not be opened
  int wal_frames{0};              // frames in the WAL after the last commit (the WAL hook)
  int64_t page_size{0};
  std::thread thread;

  void Loop();
  std::vector<std::unique_ptr<Item>> TakeBatch(std::unique_lock<std::mutex>& lock);
  std::vector<std::exception_ptr> RunBatch(Database& d, std::vector<std::unique_ptr<Item>>& batch);
  void Checkpoint(Database& d);
};

WriteQueue::WriteQueue(std::string path, const OpenOptions& options) : impl_(std::make_unique<Impl>()) {
  impl_->path = std::move(path);
  impl_->options = options;
  impl_->thread = std::thread([impl = impl_.get()] { impl->Loop(); });
}

WriteQueue::~WriteQueue() {
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->stopping = true;
  }
  impl_->wake.notify_all();
  impl_->thread.join();
}

void WriteQueue::Run(std::function<void(Database&)> job, size_t bytes, bool alone) {
  auto item = std::make_unique<Item>();
  item->job = std::move(job);
  item->bytes = bytes;
  item->alone = alone;
  std::future<void> done = item->done.get_future();
  const auto queued = std::chrono::steady_clock::now();
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    if (impl_->open_error) std::rethrow_exception(impl_->open_error);
    impl_->queue.push_back(std::move(item));
  }
  impl_->wake.notify_one();
  done.wait();
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - queued).count();
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->stats.max_wait_ms = std::max(impl_->stats.max_wait_ms, ms);
  }
  done.get();
}

WriteQueueStats WriteQueue::stats() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->stats;
}

std::vector<std::unique_ptr<Item>> WriteQueue::Impl::TakeBatch(std::unique_lock<std::mutex>&) {
  std::vector<std::unique_ptr<Item>> batch;
  size_t bytes = 0;
  while (!queue.empty()) {
    Item& next = *queue.front();
    // An alone job goes by itself; a batch stops before one.
    if (!batch.empty() && (next.alone || batch.front()->alone)) break;
    if (!batch.empty() && bytes >= options.batch_bytes) break;
    if (static_cast<int>(batch.size()) >= options.batch_jobs) break;
    bytes += next.bytes;
    batch.push_back(std::move(queue.front()));
    queue.pop_front();
  }
  return batch;
}

void WriteQueue::Impl::Loop() {
  std::unique_ptr<Database> d;
  try {
    d = std::make_unique<Database>(path, options);
    // This connection checkpoints after its own commits (Checkpoint below),
    // off the callers' path; the hook (which replaces the automatic one)
    // tells it how much the WAL holds.
    d->connection().Exec("PRAGMA wal_autocheckpoint = 0");
    sqlite3_wal_hook(d->connection().handle(), OnCommit, &wal_frames);
    page_size = d->connection().QueryInt("PRAGMA page_size");
  } catch (...) {
    std::lock_guard<std::mutex> lock(mutex);
    open_error = std::current_exception();
  }
  std::unique_lock<std::mutex> lock(mutex);
  for (;;) {
    wake.wait(lock, [&] { return stopping || !queue.empty(); });
    if (queue.empty()) return;  // stopping, and every queued job was done
    std::vector<std::unique_ptr<Item>> batch = TakeBatch(lock);
    lock.unlock();
    std::vector<std::exception_ptr> errors(batch.size(), open_error);
    if (d) errors = RunBatch(*d, batch);
    {
      std::lock_guard<std::mutex> counting(mutex);
      ++stats.batches;
      stats.jobs += static_cast<int64_t>(batch.size());
    }
    // The callers go on once their writes are committed; the checkpoint
    // (file writes and fsyncs) runs meanwhile, before the next batch.
    for (size_t i = 0; i < batch.size(); ++i) {
      if (errors[i]) batch[i]->done.set_exception(errors[i]);
      else batch[i]->done.set_value();
    }
    batch.clear();
    if (d) Checkpoint(*d);
    lock.lock();
  }
}

std::vector<std::exception_ptr> WriteQueue::Impl::RunBatch(Database& d, std::vector<std::unique_ptr<Item>>& batch) {
  Connection& c = d.connection();
  std::vector<std::exception_ptr> errors(batch.size());
  const auto run_alone = [&](size_t i) {
    try {
      if (batch[i]->alone) {
        batch[i]->job(d);
      } else {
        Transaction tx(c);
        batch[i]->job(d);
        tx.Commit();
      }
      errors[i] = nullptr;
    } catch (...) {
      errors[i] = std::current_exception();
    }
  };
  bool together = batch.size() > 1;
  if (together) {
    try {
      Transaction tx(c);
      for (size_t i = 0; i < batch.size(); ++i) {
        try {
          Transaction one(c);  // a SAVEPOINT: a failing job takes back only its own writes
          batch[i]->job(d);
          one.Commit();
        } catch (...) {
          errors[i] = std::current_exception();
          // Some failures (a full disk, I/O) end the whole transaction: then
          // the jobs before this one lost their writes too.
          if (sqlite3_get_autocommit(c.handle()) != 0) throw;
        }
      }
      tx.Commit();
    } catch (...) {
      together = false;  // nothing of the batch is committed: each on its own below
    }
  }
  if (!together) {
    for (size_t i = 0; i < batch.size(); ++i) run_alone(i);
  }
  return errors;
}

void WriteQueue::Impl::Checkpoint(Database& d) {
  sqlite3* h = d.connection().handle();
  // PASSIVE copies what no reader still needs and never waits. Only once the
  // WAL holds checkpoint_bytes (at most half its limit): one checkpoint, and
  // its two fsyncs, serve several small batches.
  const int64_t passive_at = std::min(options.checkpoint_bytes, options.wal_limit_bytes / 2);
  if (int64_t{wal_frames} * page_size >= passive_at) {
    int log = 0, done = 0;
    if (sqlite3_wal_checkpoint_v2(h, nullptr, SQLITE_CHECKPOINT_PASSIVE, &log, &done) == SQLITE_OK && log == done) {
      wal_frames = 0;  // all copied: the next commit restarts the WAL from its start
    }
    std::lock_guard<std::mutex> lock(mutex);
    ++stats.passive_checkpoints;
  }
  if (FileSize(path + "-wal") <= options.wal_limit_bytes) return;
  // Over the limit: TRUNCATE empties the file once the readers that still
  // read frames of the WAL have ended (readers starting meanwhile read the
  // database file and do not hold it up). It waits for them at most
  // wal_truncate_wait_ms, and is otherwise skipped until the next commit.
  sqlite3_busy_timeout(h, options.wal_truncate_wait_ms);
  const int rc = sqlite3_wal_checkpoint_v2(h, nullptr, SQLITE_CHECKPOINT_TRUNCATE, nullptr, nullptr);
  sqlite3_busy_timeout(h, options.busy_timeout_ms);
  if (rc == SQLITE_OK) wal_frames = 0;
  std::lock_guard<std::mutex> lock(mutex);
  if (rc == SQLITE_OK) ++stats.truncate_checkpoints;
  else ++stats.truncate_skipped;
}

}  // namespace db
