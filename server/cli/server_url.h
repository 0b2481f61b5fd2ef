#pragma once
/// The address of a vesseltune server as the CLI takes it (`--server`,
/// `health --url`): http(s)://host[:port], with or without a trailing "/",
/// optionally with a path: the prefix under which a reverse proxy publishes
/// the server (https://example.org/vesseltune/). httplib's client takes only
/// scheme://host:port, so the path is kept apart and put before every request.
#include <string>

namespace vt {

struct ServerUrl {
  std::string origin;  ///< scheme://host[:port], what httplib::Client takes
  std::string prefix;  ///< "" or "/path" without a trailing "/", put before every API path
  /// prefix + path ("/api/health" -> "/vesseltune/api/health").
  std::string Path(const std::string& path) const { return prefix + path; }
};

/// Throws ConfigError(field) when `url` is not http(s)://host[:port][/path].
ServerUrl ParseServerUrl(const std::string& url, const std::string& field);

/// The health endpoint of `url`: its own path when that already ends in
/// /api/health (the HEALTHCHECK's form), else the prefix's /api/health.
std::string HealthPath(const ServerUrl& url);

}  // namespace vt
