#include "server/jobs/event_log.h"

namespace vt {

void EventLog::Append(std::string type, std::string data) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    events_.push_back({static_cast<long>(events_.size()) + 1, std::move(type), std::move(data)});
  }
  changed_.notify_all();
}

void EventLog::Close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }
  changed_.notify_all();
}

bool EventLog::closed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return closed_;
}

std::vector<JobEvent> EventLog::WaitAfter(long after, std::chrono::milliseconds timeout, bool* closed) const {
  std::unique_lock<std::mutex> lock(mutex_);
  const auto have_news = [&] { return closed_ || static_cast<long>(events_.size()) > after; };
  changed_.wait_for(lock, timeout, have_news);
  std::vector<JobEvent> out;
  for (long i = std::max(0L, after); i < static_cast<long>(events_.size()); ++i) out.push_back(events_[i]);
  *closed = closed_;
  return out;
}

}  // namespace vt
