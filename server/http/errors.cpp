#include "server/http/errors.h"

namespace vt {

int HttpStatus(ErrorCode code) {
  switch (code) {
    case ErrorCode::kMalformedJson: return 400;
    case ErrorCode::kBadRequest: return 400;
    case ErrorCode::kUnauthorized: return 401;
    case ErrorCode::kNotFound: return 404;
    case ErrorCode::kMethodNotAllowed: return 405;
    case ErrorCode::kConflict: return 409;
    case ErrorCode::kPayloadTooLarge: return 413;
    case ErrorCode::kInvalidField: return 422;
    case ErrorCode::kInternal: return 500;
    case ErrorCode::kNotImplemented: return 501;
    case ErrorCode::kUnavailable: return 503;
  }
  return 500;
}

const char* ErrorCodeName(ErrorCode code) {
  switch (code) {
    case ErrorCode::kMalformedJson: return "malformed_json";
    case ErrorCode::kBadRequest: return "bad_request";
    case ErrorCode::kUnauthorized: return "unauthorized";
    case ErrorCode::kNotFound: return "not_found";
    case ErrorCode::kMethodNotAllowed: return "method_not_allowed";
    case ErrorCode::kConflict: return "conflict";
    case ErrorCode::kPayloadTooLarge: return "payload_too_large";
    case ErrorCode::kInvalidField: return "invalid_field";
    case ErrorCode::kInternal: return "internal";
    case ErrorCode::kNotImplemented: return "not_implemented";
    case ErrorCode::kUnavailable: return "unavailable";
  }
  return "internal";
}

nlohmann::json ErrorBody(ErrorCode code, const std::string& message, const std::string& field) {
  // "field" is always present (null when no single field is at fault) so that
  // clients can read it without checking.
  nlohmann::json error = {{"code", ErrorCodeName(code)}, {"message", message}, {"field", nullptr}};
  if (!field.empty()) error["field"] = field;
  return {{"error", error}};
}

void SendError(httplib::Response& res, ErrorCode code, const std::string& message, const std::string& field) {
  res.status = HttpStatus(code);
  res.set_content(ErrorBody(code, message, field).dump(), "application/json");
}

}  // namespace vt
