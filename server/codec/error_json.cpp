#include "server/codec/error_json.h"

namespace vt {

const char* ErrorCodeName(ErrorCode code) {
  switch (code) {
    case ErrorCode::kMalformedJson: return "malformed_json";
    case ErrorCode::kBadRequest: return "bad_request";
    case ErrorCode::kUnauthorized: return "unauthorized";
    case ErrorCode::kForbidden: return "forbidden";
    case ErrorCode::kNotFound: return "not_found";
    case ErrorCode::kMethodNotAllowed: return "method_not_allowed";
    case ErrorCode::kRequestTimeout: return "request_timeout";
    case ErrorCode::kConflict: return "conflict";
    case ErrorCode::kLengthRequired: return "length_required";
    case ErrorCode::kPayloadTooLarge: return "payload_too_large";
    case ErrorCode::kUriTooLong: return "uri_too_long";
    case ErrorCode::kUnsupportedMediaType: return "unsupported_media_type";
    case ErrorCode::kRangeNotSatisfiable: return "range_not_satisfiable";
    case ErrorCode::kInvalidField: return "invalid_field";
    case ErrorCode::kHeaderTooLarge: return "header_too_large";
    case ErrorCode::kInternal: return "internal";
    case ErrorCode::kDatabaseCorrupt: return "database_corrupt";
    case ErrorCode::kNotImplemented: return "not_implemented";
    case ErrorCode::kUnavailable: return "unavailable";
  }
  return "internal";
}

std::optional<ErrorCode> ErrorCodeFromName(const std::string& name) {
  for (int i = 0; i <= static_cast<int>(ErrorCode::kUnavailable); ++i) {
    const auto code = static_cast<ErrorCode>(i);
    if (name == ErrorCodeName(code)) return code;
  }
  return std::nullopt;
}

nlohmann::json ErrorBody(ErrorCode code, const std::string& message, const std::string& field) {
  // "field" is always present (null when no single field is at fault) so that
  // clients can read it without checking.
  nlohmann::json error = {{"code", ErrorCodeName(code)}, {"message", message}, {"field", nullptr}};
  if (!field.empty()) error["field"] = field;
  return {{"error", error}};
}

std::string Printable(const std::string& text, size_t max_bytes) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const size_t n = text.size();
  for (size_t i = 0; i < n && out.size() < max_bytes;) {
    // Length of the UTF-8 sequence starting at s[i], 0 when it is not one
    // (overlong forms, surrogates and code points past U+10FFFF included).
    size_t len = 0;
    const unsigned char c = s[i];
    if (c >= 0x20 && c < 0x7F) len = 1;
    else if (c >= 0xC2 && c <= 0xDF) len = 2;
    else if (c >= 0xE0 && c <= 0xEF) len = 3;
    else if (c >= 0xF0 && c <= 0xF4) len = 4;
    bool ok = len > 0 && i + len <= n;
    for (size_t k = 1; ok && k < len; ++k) ok = (s[i + k] & 0xC0) == 0x80;
    if (ok && len == 3) {
      ok = !(c == 0xE0 && s[i + 1] < 0xA0) && !(c == 0xED && s[i + 1] >= 0xA0);
    }
    if (ok && len == 4) ok = !(c == 0xF0 && s[i + 1] < 0x90) && !(c == 0xF4 && s[i + 1] >= 0x90);
    if (ok) {
      out.append(text, i, len);
      i += len;
    } else {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
      i += 1;
    }
  }
  if (out.size() >= max_bytes && text.size() > max_bytes) out += "...";
  return out;
}

}  // namespace vt
