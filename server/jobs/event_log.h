#pragma once
/// The ordered events of one job (one per evaluation, one per state change),
/// appended by the job's thread and read by any number of Server-Sent Event
/// streams. Every event keeps its sequence number, so a stream that
/// reconnects with Last-Event-ID continues where it stopped.
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <vector>

namespace vt {

struct JobEvent {
  long id{0};          ///< 1, 2, 3 ... in order of Append
  std::string type;    ///< "evaluation", "state", ...
  std::string data;    ///< one line of JSON
};

class EventLog {
 public:
  void Append(std::string type, std::string data);
  /// No more events: streams end after the last one.
  void Close();
  bool closed() const;

  /// Waits up to `timeout` for events with id > `after`; returns them (possibly
  /// none) and sets *closed when no more will come after those returned.
  std::vector<JobEvent> WaitAfter(long after, std::chrono::milliseconds timeout, bool* closed) const;

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::vector<JobEvent> events_;
  bool closed_{false};
};

}  // namespace vt
