#pragma once
/// The server's own counters for GET /metrics, in the Prometheus text format
/// (version 0.0.4): requests by route and status, a latency histogram,
/// simulation steps and their seconds, plus gauges read at scrape time (runs
/// stored, jobs by state, heavy downloads and event streams open) through
/// callbacks. Thread-safe; one mutex, held only
/// to bump a counter.
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <tuple>
#include <utility>

namespace vt {

class ServerMetrics {
 public:
  /// Upper bounds (s) of the latency histogram's buckets (+Inf is implicit).
  static constexpr std::array<double, 12> kLatencyBuckets = {0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025,
                                                             0.05,   0.1,   0.25,   0.5,   1.0,  2.5};

  /// `route` is the route's pattern ("/api/runs/{id}"), never the raw path, so
  /// that the number of series stays bounded.
  void CountRequest(const std::string& method, const std::string& route, int status, double seconds);
  void CountSimulation(long steps, double seconds);

  /// Gauges computed when /metrics is scraped.
  std::function<long()> runs_stored;
  std::function<std::map<std::string, long>()> jobs_by_state;
  /// Heavy downloads and event streams holding a slot of their cap: a client
  /// (or a test) sees here when a finished response has given its slot back.
  std::function<long()> downloads_in_progress;
  std::function<long()> event_streams_open;
  /// Bytes of the memory budget held by simulations in progress, and the budget.
  std::function<std::pair<size_t, size_t>()> memory;

  std::string RenderPrometheus() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::tuple<std::string, std::string, int>, std::uint64_t> requests_;
  std::array<std::uint64_t, kLatencyBuckets.size()> bucket_counts_{};
  std::uint64_t latency_count_{0};
  double latency_sum_{0.0};
  std::uint64_t simulation_steps_{0};
  double simulation_seconds_{0.0};
  std::uint64_t simulations_{0};
};

}  // namespace vt
