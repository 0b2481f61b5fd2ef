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

namespace {

/// One metric without labels: its HELP and TYPE lines and its one sample.
template <typename Value>
void Sample(std::ostream& out, const char* name, const char* type, const char* help, Value value) {
  out << "# HELP " << name << ' ' << help << "\n# TYPE " << name << ' ' << type << "\n" << name << ' ' << value << "\n";
}

}  // namespace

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
  Sample(out, "vesseltune_runs_stored", "gauge", "Runs in the database.", stored);
  out << "# HELP vesseltune_jobs Tuning jobs by state.\n# TYPE vesseltune_jobs gauge\n";
  for (const auto& [state, count] : jobs) out << "vesseltune_jobs{state=\"" << EscapeLabel(state) << "\"} " << count << "\n";
  Sample(out, "vesseltune_downloads_in_progress", "gauge", "Heavy downloads holding a slot of --max-downloads.",
         downloads);
  Sample(out, "vesseltune_event_streams_open", "gauge", "Event streams holding a slot of their cap.", streams);
  Sample(out, "vesseltune_memory_reserved_bytes", "gauge",
         "Memory budget (--max-memory) held by simulations in progress.", memory_in_use);
  Sample(out, "vesseltune_memory_budget_bytes", "gauge", "The memory budget of simulations (--max-memory).",
         memory_limit);
  Sample(out, "vesseltune_simulations_total", "counter", "Simulations run by the API (runs and comparisons).",
         simulations_);
  Sample(out, "vesseltune_simulation_steps_total", "counter", "Plant steps simulated by the API.", simulation_steps_);
  Sample(out, "vesseltune_simulation_seconds_total", "counter", "Wall-clock seconds the API spent simulating.",
         simulation_seconds_);
  Sample(out, "vesseltune_simulation_steps_per_second", "gauge",
         "Plant steps per wall-clock second over every simulation so far.",
         simulation_seconds_ > 0 ? static_cast<double>(simulation_steps_) / simulation_seconds_ : 0.0);
  return out.str();
}

}  // namespace vt
