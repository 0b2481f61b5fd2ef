#include "server/http/access_log.h"

#include <chrono>

#include <nlohmann/json.hpp>

#include "db/query.h"
#include "engine/config_error.h"

namespace vt {

AccessLog::AccessLog(const std::string& target) {
  if (target.empty()) return;
  if (target == "-") {
    out_ = stderr;
    return;
  }
  out_ = std::fopen(target.c_str(), "a");
  if (out_ == nullptr) throw ConfigError("--access-log", "cannot open '" + target + "' for appending");
  owned_ = true;
}

AccessLog::~AccessLog() {
  if (owned_) std::fclose(out_);
}

void AccessLog::Write(const AccessLogEntry& e) {
  if (out_ == nullptr) return;
  using namespace std::chrono;
  const auto now_ms = duration_cast<milliseconds>(system_clock::now().time_since_epoch()).count();
  const nlohmann::ordered_json line = {{"time", db::FormatTimeMs(now_ms)}, {"method", e.method}, {"path", e.path},
                               {"route", e.route},                 {"status", e.status}, {"ms", e.ms},
                               {"bytes", e.bytes}};
  const std::string text = line.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
  std::lock_guard<std::mutex> lock(mutex_);
  std::fwrite(text.data(), 1, text.size(), out_);
  std::fflush(out_);
}

}  // namespace vt
