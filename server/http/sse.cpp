#include "server/http/sse.h"

#include <algorithm>
#include <chrono>

#include "server/http/errors.h"

namespace vt {
namespace {

long StartAfter(const httplib::Request& req) {
  std::string text = req.get_header_value("Last-Event-ID");
  if (text.empty() && req.has_param("after")) text = req.get_param_value("after");
  if (text.empty()) return 0;
  try {
    size_t used = 0;
    const long v = std::stol(text, &used);
    if (used != text.size() || v < 0) throw std::invalid_argument(text);
    return v;
  } catch (const std::exception&) {
    throw ApiError(ErrorCode::kBadRequest, "must be a non-negative integer event id, got '" + text + "'",
                   req.has_param("after") ? "after" : "Last-Event-ID");
  }
}

}  // namespace

bool StreamSlots::TryAcquire() {
  int now = open_.load();
  while (now < max_) {
    if (open_.compare_exchange_weak(now, now + 1)) return true;
  }
  return false;
}

std::string FormatSse(const JobEvent& e) {
  return "id: " + std::to_string(e.id) + "\nevent: " + e.type + "\ndata: " + e.data + "\n\n";
}

void ServeEventStream(std::shared_ptr<const EventLog> log, StreamSlots& slots, const StreamSettings& settings,
                      const httplib::Request& req, httplib::Response& res) {
  const long start_after = StartAfter(req);
  if (!slots.TryAcquire()) {
    throw ApiError(ErrorCode::kUnavailable,
                   "too many open event streams (" + std::to_string(slots.max()) + "); retry later");
  }
  res.set_header("Cache-Control", "no-cache");
  res.set_header("X-Accel-Buffering", "no");
  struct StreamState {
    long next_after;
    std::chrono::steady_clock::time_point last_write{std::chrono::steady_clock::now()};
  };
  auto state = std::make_shared<StreamState>(StreamState{start_after});
  res.set_chunked_content_provider(
      "text/event-stream",
      [log, state, settings](size_t, httplib::DataSink& sink) {
        using namespace std::chrono;
        if (settings.stopping != nullptr && *settings.stopping) return false;
        bool closed = false;
        // Wake at the next heartbeat and at least every second (for the stop
        // flag), and never spin: 0.11.4 calls the provider again at once.
        const auto heartbeat_due = state->last_write + milliseconds(settings.heartbeat_ms);
        const auto wait = std::clamp(duration_cast<milliseconds>(heartbeat_due - steady_clock::now()),
                                     milliseconds(1), milliseconds(1000));
        const auto events = log->WaitAfter(state->next_after, wait, &closed);
        std::string chunk;
        for (const JobEvent& e : events) {
          chunk += FormatSse(e);
          state->next_after = e.id;
        }
        const auto now = steady_clock::now();
        if (chunk.empty() && now - state->last_write >= milliseconds(settings.heartbeat_ms)) chunk = ": heartbeat\n\n";
        if (!chunk.empty()) {
          if (!sink.write(chunk.data(), chunk.size())) return false;
          state->last_write = now;
        }
        if (closed) sink.done();
        return true;
      },
      [&slots](bool) { slots.Release(); });
}

}  // namespace vt
