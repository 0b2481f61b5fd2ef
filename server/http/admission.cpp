#include "server/http/admission.h"

#include <arpa/inet.h>

#include <algorithm>
#include <cctype>
#include <charconv>

#include "engine/config_error.h"
#include "server/http/connections.h"
#include "server/http/errors.h"
#include "server/http/framing.h"

namespace vt {
namespace {

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool IsWrite(const std::string& method) {
  return method == "POST" || method == "PUT" || method == "PATCH" || method == "DELETE";
}

/// Splits "name:port", "[v6]:port", "name" into the name and the port text.
void SplitHost(const std::string& host, std::string& name, std::string& port) {
  if (!host.empty() && host[0] == '[') {
    const size_t close = host.find(']');
    name = host.substr(1, close == std::string::npos ? std::string::npos : close - 1);
    port = close != std::string::npos && close + 1 < host.size() && host[close + 1] == ':' ? host.substr(close + 2) : "";
    return;
  }
  const size_t colon = host.rfind(':');
  name = colon == std::string::npos ? host : host.substr(0, colon);
  port = colon == std::string::npos ? "" : host.substr(colon + 1);
}

bool IsIpLiteral(const std::string& name) {
  unsigned char buf[sizeof(in6_addr)];
  return inet_pton(AF_INET, name.c_str(), buf) == 1 || inet_pton(AF_INET6, name.c_str(), buf) == 1;
}

/// DNS rebinding needs a name the attacker controls: IP literals and
/// localhost are always the server's own; other names only when listed.
bool HostAllowed(const std::vector<std::string>& allowed, const std::string& host_header) {
  const std::string host = Lower(host_header);
  std::string name, port;
  SplitHost(host, name, port);
  if (name.empty()) return false;
  for (char c : port) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  if (IsIpLiteral(name) || name == "localhost") return true;
  for (const std::string& a : allowed) {
    if (a == "*" || a == host || a == name) return true;
  }
  return false;
}

/// Compares in time independent of where the strings differ. The scheme is
/// case-insensitive (RFC 9110 11.1).
bool TokenMatches(const std::string& expected, const httplib::Request& req) {
  // The whole stored value: get_header_value() is a C string, which ends at
  // the first NUL ("Bearer TOKEN\0junk" would read as the token).
  const auto found = req.headers.find("Authorization");
  if (found == req.headers.end() || req.get_header_value_count("Authorization") != 1) return false;
  const std::string& header = found->second;
  const std::string scheme = "bearer ";
  if (header.size() < scheme.size() || Lower(header.substr(0, scheme.size())) != scheme) return false;
  const std::string given = header.substr(header.find_first_not_of(' ', scheme.size()) == std::string::npos
                                              ? header.size()
                                              : header.find_first_not_of(' ', scheme.size()));
  unsigned diff = given.size() == expected.size() ? 0u : 1u;
  for (size_t i = 0; i < expected.size(); ++i) {
    diff |= static_cast<unsigned char>(expected[i]) ^ static_cast<unsigned char>(i < given.size() ? given[i] : 0);
  }
  return diff == 0;
}

bool Refuse(httplib::Response& res, ErrorCode code, const std::string& message, const std::string& field = "") {
  SendError(res, code, message, field);
  res.set_header("Connection", "close");
  CloseConnectionAfterResponse();
  return false;
}

bool IsApiPath(const std::string& path) { return path.rfind("/api/", 0) == 0 || path == "/metrics"; }

}  // namespace

std::vector<std::string> ParseAllowedHosts(const std::string& list) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= list.size()) {
    const size_t comma = std::min(list.find(',', start), list.size());
    std::string item = Lower(list.substr(start, comma - start));
    item.erase(0, item.find_first_not_of(' '));
    item.erase(item.find_last_not_of(' ') + 1);
    if (!item.empty()) {
      for (char c : item) {
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == ':' || c == '*' ||
              c == '[' || c == ']')) {
          throw ConfigError("--allowed-hosts", "'" + item + "' is not a host name or name:port");
        }
      }
      out.push_back(item);
    }
    start = comma + 1;
  }
  return out;
}

bool AdmitRequest(const AdmissionRules& rules, httplib::Request& req, httplib::Response& res) {
  // The raw header block's verdict (server/http/framing.h), before anything
  // the library parsed from it is believed.
  if (const Framing* framing = CurrentFraming(); framing != nullptr && framing->refusal) {
    req.ranges.clear();
    return Refuse(res, framing->refusal->code, framing->refusal->message, framing->refusal->field);
  }
  // First, so that a refusal below is not cut into ranges either. Static
  // files: the whole file instead of a multipart answer.
  if (IsApiPath(req.path) || req.ranges.size() > 1) req.ranges.clear();
  if (!HostAllowed(rules.allowed_hosts, req.get_header_value("Host"))) {
    return Refuse(res, ErrorCode::kForbidden,
                  "this server does not answer to that Host (add the name to --allowed-hosts)", "Host");
  }
  if (req.method == "OPTIONS") {
    return Refuse(res, ErrorCode::kForbidden, "cross-origin requests are not served: the API sends no CORS headers");
  }
  if (!IsWrite(req.method)) return true;

  if (req.has_header("Origin") && req.get_header_value("Origin") != "http://" + req.get_header_value("Host")) {
    return Refuse(res, ErrorCode::kForbidden, "writes from another origin are refused", "Origin");
  }
  if (!rules.token.empty() && !TokenMatches(rules.token, req)) {
    return Refuse(res, ErrorCode::kUnauthorized, "writes need the header 'Authorization: Bearer TOKEN'",
                  "Authorization");
  }
  if (req.has_header("Content-Encoding") && Lower(req.get_header_value("Content-Encoding")) != "identity") {
    return Refuse(res, ErrorCode::kUnsupportedMediaType, "compressed request bodies are not accepted",
                  "Content-Encoding");
  }
  if (req.has_header("Transfer-Encoding")) {
    return Refuse(res, ErrorCode::kLengthRequired, "send the body with a Content-Length (chunked bodies are refused)",
                  "Transfer-Encoding");
  }
  if (!req.has_header("Content-Length")) {
    // No framing: no body (RFC 9112 6.3). Whatever follows is not read as
    // another request: the connection closes after the answer.
    req.headers.emplace("Content-Length", "0");
    CloseConnectionAfterResponse();
    res.set_header("Connection", "close");
    return true;
  }
  const std::string text = req.get_header_value("Content-Length");
  unsigned long long length = 0;
  const auto parsed = std::from_chars(text.data(), text.data() + text.size(), length);
  if (text.empty() || parsed.ec != std::errc() || parsed.ptr != text.data() + text.size() ||
      req.get_header_value_count("Content-Length") != 1) {
    return Refuse(res, ErrorCode::kBadRequest, "Content-Length is not one whole number", "Content-Length");
  }
  if (length > rules.body_limit) {
    return Refuse(res, ErrorCode::kPayloadTooLarge,
                  "the body is over the limit of " + std::to_string(rules.body_limit) + " bytes");
  }
  if (length > 0) {
    const std::string type = Lower(req.get_header_value("Content-Type"));
    const std::string media = type.substr(0, type.find(';'));
    if (media.substr(0, media.find_last_not_of(' ') + 1) != "application/json") {
      return Refuse(res, ErrorCode::kUnsupportedMediaType, "request bodies must be 'Content-Type: application/json'",
                    "Content-Type");
    }
  }
  return true;
}

}  // namespace vt
