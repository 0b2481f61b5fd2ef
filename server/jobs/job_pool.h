#pragma once
/// Long work (tuning jobs) on a bounded pool of worker threads, never on the
/// HTTP threads. A job reports through its EventLog (one "state" event per
/// state change, plus whatever the work appends, e.g. one "evaluation" per
/// evaluation) and polls ShouldStop() between units of work: Cancel() asks it
/// to stop as `cancelled`, Shutdown() as `interrupted` (SIGTERM: a checkpoint
/// that can be resumed).
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "db/job.h"
#include "server/jobs/event_log.h"

namespace vt {

class Job {
 public:
  Job(int64_t id, std::string kind) : id_(id), kind_(std::move(kind)) {}

  int64_t id() const { return id_; }
  const std::string& kind() const { return kind_; }
  /// The same state type as the job's stored row, so the two cannot drift.
  db::JobStatus state() const;
  /// Records the state and appends a "state" event {"id","state"[,"error"]}
  /// with the state's stored name.
  void SetState(db::JobStatus state, const std::string& error = "");
  bool Finished() const;

  void RequestCancel() {
    cancel_requested_ = true;
    stop_ = true;
  }
  void RequestInterrupt() {
    interrupt_requested_ = true;
    stop_ = true;
  }
  bool cancel_requested() const { return cancel_requested_; }
  bool interrupt_requested() const { return interrupt_requested_; }
  bool ShouldStop() const { return stop_; }
  /// Set by either request: what a worker that polls one flag (the tuner) watches.
  const std::atomic<bool>& stop_flag() const { return stop_; }

  EventLog& events() { return events_; }

 private:
  const int64_t id_;
  const std::string kind_;
  mutable std::mutex mutex_;
  db::JobStatus state_{db::JobStatus::kQueued};
  std::atomic<bool> cancel_requested_{false};
  std::atomic<bool> interrupt_requested_{false};
  std::atomic<bool> stop_{false};
  EventLog events_;
};

/// The work of a job: runs on a worker thread; sets the final state itself
/// (done, failed, cancelled, interrupted); a state still "running" when it
/// returns becomes "done", and an exception becomes "failed" with its message.
using JobWork = std::function<void(Job&)>;

class JobPool {
 public:
  JobPool(int workers, int max_queued);
  ~JobPool();
  JobPool(const JobPool&) = delete;
  JobPool& operator=(const JobPool&) = delete;

  /// Queues the job; nullptr when max_queued jobs are already waiting or the
  /// pool is shutting down.
  std::shared_ptr<Job> Submit(int64_t id, const std::string& kind, JobWork work);
  /// A job submitted to this process (kept until 256 newer ones finished).
  std::shared_ptr<Job> Find(int64_t id) const;
  /// Every job asked to stop as interrupted, queued ones marked so without
  /// running; waits for the workers. Idempotent.
  void Shutdown();
  /// Asks running jobs to stop (interrupted) without waiting.
  void InterruptAll();

 private:
  struct Task {
    std::shared_ptr<Job> job;
    JobWork work;
  };
  void WorkerLoop();
  void Forget();  ///< drops the oldest finished jobs beyond the kept number

  const size_t max_queued_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Task> queue_;
  std::map<int64_t, std::shared_ptr<Job>> jobs_;
  bool shutting_down_{false};
  std::vector<std::thread> workers_;
};

}  // namespace vt
