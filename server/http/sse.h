#pragma once
/// Server-Sent Events over cpp-httplib 0.11.4, where each open stream holds
/// one HTTP worker thread for its lifetime: streams are capped (StreamSlots,
/// 503 beyond), and each stream's provider wakes at least once a second so a
/// server stop is noticed, and writes a heartbeat comment line when no event
/// came for a while so a vanished client makes the write fail and frees the
/// thread.
#include <atomic>
#include <memory>

#include "server/http/http_lib.h"

#include "server/jobs/event_log.h"

namespace vt {

class StreamSlots {
 public:
  explicit StreamSlots(int max) : max_(max) {}
  /// false when every slot is taken.
  bool TryAcquire();
  void Release() { --open_; }
  int open() const { return open_; }
  int max() const { return max_; }

 private:
  const int max_;
  std::atomic<int> open_{0};
};

struct StreamSettings {
  int heartbeat_ms{10'000};
  const std::atomic<bool>* stopping{nullptr};  ///< the stream ends when it becomes true
};

/// Answers `req` with the events of `log` after Last-Event-ID (header) or
/// ?after=N, then the later ones as they come, and ends the response when the
/// log is closed and drained. Throws ApiError(kUnavailable) when no slot is free.
void ServeEventStream(std::shared_ptr<const EventLog> log, StreamSlots& slots, const StreamSettings& settings,
                      const httplib::Request& req, httplib::Response& res);

/// One event in the wire format: "id: N\nevent: TYPE\ndata: JSON\n\n".
std::string FormatSse(const JobEvent& e);

}  // namespace vt
