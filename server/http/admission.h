#pragma once
/// What every request must pass before it is routed and before its body is
/// read (cpp-httplib calls the pre-routing hook right after the headers, and
/// the 100-continue handler before it): the raw header block's framing
/// (server/http/framing.h), the Host it was sent to, the CORS preflight, the
/// Origin of a write, the token, the body's size, its encoding and media type. A refusal
/// is the API's error body and closes the connection, so the unread body is
/// never taken for the next request. Range is ignored on API routes and
/// limited to one range on static files (the library builds every part of a
/// multi-range answer in memory).
#include <string>
#include <vector>

#include "server/http/http_lib.h"

namespace vt {

struct AdmissionRules {
  std::string token;                       ///< empty: writes are open
  size_t body_limit{1 << 20};
  std::vector<std::string> allowed_hosts;  ///< names besides IP literals and localhost; "*": any
};

/// True when the request may go on; otherwise `res` holds the refusal.
bool AdmitRequest(const AdmissionRules& rules, httplib::Request& req, httplib::Response& res);

/// `--allowed-hosts a,b:8080`: lower-cased, validated (ConfigError names the option).
std::vector<std::string> ParseAllowedHosts(const std::string& list);

}  // namespace vt
