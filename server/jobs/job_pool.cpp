#include "server/jobs/job_pool.h"

#include <algorithm>

#include <nlohmann/json.hpp>

namespace vt {
namespace {

constexpr size_t kFinishedJobsKept = 256;

}  // namespace

db::JobStatus Job::state() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return state_;
}

// Interrupted is not terminal for the stored row (it can be resumed), but this
// process's run of the job has ended.
bool Job::Finished() const {
  const db::JobStatus s = state();
  return db::IsTerminal(s) || s == db::JobStatus::kInterrupted;
}

void Job::SetState(db::JobStatus state, const std::string& error) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    state_ = state;
  }
  nlohmann::json data = {{"id", id_}, {"state", std::string(db::ToString(state))}};
  if (!error.empty()) data["error"] = error;
  events_.Append("state", data.dump());
}

JobPool::JobPool(int workers, int max_queued) : max_queued_(static_cast<size_t>(std::max(0, max_queued))) {
  for (int i = 0; i < std::max(1, workers); ++i) workers_.emplace_back([this] { WorkerLoop(); });
}

JobPool::~JobPool() { Shutdown(); }

std::shared_ptr<Job> JobPool::Submit(int64_t id, const std::string& kind, JobWork work) {
  auto job = std::make_shared<Job>(id, kind);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (shutting_down_ || queue_.size() >= max_queued_) return nullptr;
    job->SetState(db::JobStatus::kQueued);  // before a worker can see it, so the events stay in order
    jobs_[id] = job;
    queue_.push_back({job, std::move(work)});
    Forget();
  }
  wake_.notify_one();
  return job;
}

std::shared_ptr<Job> JobPool::Find(int64_t id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = jobs_.find(id);
  return it == jobs_.end() ? nullptr : it->second;
}

void JobPool::InterruptAll() {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& [id, job] : jobs_) job->RequestInterrupt();
}

void JobPool::Shutdown() {
  std::deque<Task> never_started;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (shutting_down_ && workers_.empty()) return;
    shutting_down_ = true;
    for (auto& [id, job] : jobs_) job->RequestInterrupt();
    never_started.swap(queue_);
  }
  wake_.notify_all();
  for (Task& t : never_started) {
    // The work still gets the chance to record the interruption (e.g. in the
    // database): it sees ShouldStop() at once.
    t.job->SetState(db::JobStatus::kRunning);
    try {
      t.work(*t.job);
    } catch (...) {
    }
    if (!t.job->Finished()) t.job->SetState(db::JobStatus::kInterrupted);
    t.job->events().Close();
  }
  for (std::thread& w : workers_) w.join();
  workers_.clear();
}

void JobPool::WorkerLoop() {
  for (;;) {
    Task task;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return shutting_down_ || !queue_.empty(); });
      if (queue_.empty()) return;
      task = std::move(queue_.front());
      queue_.pop_front();
    }
    Job& job = *task.job;
    job.SetState(db::JobStatus::kRunning);
    try {
      task.work(job);
      if (!job.Finished()) job.SetState(db::JobStatus::kDone);
    } catch (const std::exception& e) {
      job.SetState(db::JobStatus::kFailed, e.what());
    } catch (...) {
      job.SetState(db::JobStatus::kFailed, "unknown error");
    }
    job.events().Close();
  }
}

void JobPool::Forget() {
  size_t finished = 0;
  for (auto it = jobs_.rbegin(); it != jobs_.rend(); ++it) finished += it->second->Finished() ? 1 : 0;
  for (auto it = jobs_.begin(); it != jobs_.end() && finished > kFinishedJobsKept;) {
    if (it->second->Finished()) {
      it = jobs_.erase(it);
      --finished;
    } else {
      ++it;
    }
  }
}

}  // namespace vt
