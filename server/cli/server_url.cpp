#include "server/cli/server_url.h"

#include <regex>

#include "engine/config_error.h"

namespace vt {

ServerUrl ParseServerUrl(const std::string& url, const std::string& field) {
  // scheme, then an authority without '/', '?', '#' or spaces, then an optional path.
  static const std::regex form(R"(^(https?://[^/?#\s]+)(/[^?#\s]*)?$)", std::regex::icase);
  std::smatch m;
  if (!std::regex_match(url, m, form)) {
    throw ConfigError(field, "not an http://host:port[/path] URL: '" + url + "'");
  }
  ServerUrl u{m[1].str(), m[2].str()};
  while (!u.prefix.empty() && u.prefix.back() == '/') u.prefix.pop_back();
  return u;
}

std::string HealthPath(const ServerUrl& url) {
  static const std::string health = "/api/health";
  const std::string& p = url.prefix;
  const bool is_health = p.size() >= health.size() && p.compare(p.size() - health.size(), health.size(), health) == 0;
  return is_health ? p : url.Path(health);
}

}  // namespace vt
