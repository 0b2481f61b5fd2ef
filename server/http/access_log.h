#pragma once
/// The structured access log: one JSON line per request
/// {"time":"2026-12-14T19:00:00.123Z","method":"GET","path":"/api/runs/7",
///  "route":"/api/runs/{id}","status":200,"ms":0.42,"bytes":913}
/// to stderr ("-"), a file (appended), or nowhere ("").
#include <cstdio>
#include <mutex>
#include <string>

namespace vt {

struct AccessLogEntry {
  std::string method;
  std::string path;
  std::string route;
  int status{0};
  double ms{0.0};
  size_t bytes{0};
};

class AccessLog {
 public:
  /// Throws ConfigError("--access-log") when the file cannot be opened.
  explicit AccessLog(const std::string& target);
  ~AccessLog();
  AccessLog(const AccessLog&) = delete;
  AccessLog& operator=(const AccessLog&) = delete;

  void Write(const AccessLogEntry& entry);

 private:
  std::mutex mutex_;
  std::FILE* out_{nullptr};
  bool owned_{false};
};

}  // namespace vt
