#include "server/http/metrics.h"

#include <sstream>

namespace vt {
namespace {

/// Label values escape backslash, double quote and newline (exposition format).
std::string EscapeLabel(const std::string& v) {
  std::string out;
  for (char c : v) {
    if (c == '\\' || c == '"') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out;
}

}  // namespace

void ServerMetrics::CountRequest(const std::string& method, const std::string& route, int status, double seconds) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++requests_[{method, route, status}];
  for (size_t i = 0; i < kLatencyBuckets.size(); ++i) {
    if (seconds <= kLatencyBuckets[i]) ++bucket_counts_[i];
  }
  ++latency_count_;
  latency_sum_ += seconds;
}

void ServerMetrics::CountSimulation(long steps, double seconds) {
  std::lock_guard<std::mutex> lock(mutex_);
  simulation_steps_ += static_cast<std::uint64_t>(steps);
  simulation_seconds_ += seconds;
  ++simulations_;
}

std::string ServerMetrics::RenderPrometheus() const {
  // Gauges first, outside the lock: the callbacks query the database.
  const long stored = runs_stored ? runs_stored() : 0;
  const std::map<std::string, long> jobs = jobs_by_state ? jobs_by_state() : std::map<std::string, long>{};
  const long downloads = downloads_in_progress ? downloads_in_progress() : 0;
  const long streams = event_streams_open ? event_streams_open() : 0;
  const auto [memory_in_use, memory_limit] = memory ? memory() : std::pair<size_t, size_t>{};

  std::ostringstream out;
  std::lock_guard<std::mutex> lock(mutex_);
  out << "# HELP vesseltune_http_requests_total HTTP requests by method, route and status.\n"
         "# TYPE vesseltune_http_requests_total counter\n";
  for (const auto& [key, count] : requests_) {
    const auto& [method, route, status] = key;
    out << "vesseltune_http_requests_total{method=\"" << EscapeLabel(method) << "\",route=\"" << EscapeLabel(route)
        << "\",status=\"" << status << "\"} " << count << "\n";
  }
  out << "# HELP vesseltune_http_request_duration_seconds Time from routing to the response written.\n"
         "# TYPE vesseltune_http_request_duration_seconds histogram\n";
  for (size_t i = 0; i < kLatencyBuckets.size(); ++i) {
    out << "vesseltune_http_request_duration_seconds_bucket{le=\"" << kLatencyBuckets[i] << "\"} " << bucket_counts_[i]
        << "\n";
  }
  out << "vesseltune_http_request_duration_seconds_bucket{le=\"+Inf\"} " << latency_count_ << "\n"
      << "vesseltune_http_request_duration_seconds_sum " << latency_sum_ << "\n"
      << "vesseltune_http_request_duration_seconds_count " << latency_count_ << "\n";
  out << "# HELP vesseltune_runs_stored Runs in the database.\n# TYPE vesseltune_runs_stored gauge\n"
      << "vesseltune_runs_stored " << stored << "\n";
  out << "# HELP vesseltune_jobs Tuning jobs by state.\n# TYPE vesseltune_jobs gauge\n";
  for (const auto& [state, count] : jobs) out << "vesseltune_jobs{state=\"" << EscapeLabel(state) << "\"} " << count << "\n";
  out << "# HELP vesseltune_downloads_in_progress Heavy downloads holding a slot of --max-downloads.\n"
         "# TYPE vesseltune_downloads_in_progress gauge\n"
      << "vesseltune_downloads_in_progress " << downloads << "\n"
      << "# HELP vesseltune_event_streams_open Event streams holding a slot of their cap.\n"
         "# TYPE vesseltune_event_streams_open gauge\n"
      << "vesseltune_event_streams_open " << streams << "\n";
  out << "# HELP vesseltune_memory_reserved_bytes Memory budget (--max-memory) held by simulations in progress.\n"
         "# TYPE vesseltune_memory_reserved_bytes gauge\n"
      << "vesseltune_memory_reserved_bytes " << memory_in_use << "\n"
      << "# HELP vesseltune_memory_budget_bytes The memory budget of simulations (--max-memory).\n"
         "# TYPE vesseltune_memory_budget_bytes gauge\n"
      << "vesseltune_memory_budget_bytes " << memory_limit << "\n";
  out << "# HELP vesseltune_simulations_total Simulations run by the API (runs and comparisons).\n"
         "# TYPE vesseltune_simulations_total counter\n"
      << "vesseltune_simulations_total " << simulations_ << "\n"
      << "# HELP vesseltune_simulation_steps_total Plant steps simulated by the API.\n"
         "# TYPE vesseltune_simulation_steps_total counter\n"
      << "vesseltune_simulation_steps_total " << simulation_steps_ << "\n"
      << "# HELP vesseltune_simulation_seconds_total Wall-clock seconds the API spent simulating.\n"
         "# TYPE vesseltune_simulation_seconds_total counter\n"
      << "vesseltune_simulation_seconds_total " << simulation_seconds_ << "\n"
      << "# HELP vesseltune_simulation_steps_per_second Plant steps per wall-clock second over every simulation so far.\n"
         "# TYPE vesseltune_simulation_steps_per_second gauge\n"
      << "vesseltune_simulation_steps_per_second "
      << (simulation_seconds_ > 0 ? static_cast<double>(simulation_steps_) / simulation_seconds_ : 0.0) << "\n";
  return out.str();
}

}  // namespace vt
