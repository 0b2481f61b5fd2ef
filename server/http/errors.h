#pragma once
/// The API's errors: one enum, one status per code, one JSON body
/// {"error":{"code":"invalid_field","message":"...","field":"params.omega_11"}}
/// ("field" is null when no single field is at fault).
/// Handlers throw ApiError (or vt::ConfigError, which maps to invalid_field 422);
/// the route wrapper in http_server.cpp turns either into the response.
#include <stdexcept>
#include <string>

#include "server/http/http_lib.h"
#include <nlohmann/json.hpp>

namespace vt {

enum class ErrorCode {
  kMalformedJson,     ///< 400: the body is not JSON (NaN/Infinity literals included)
  kBadRequest,        ///< 400: a query string or path value that cannot be parsed
  kUnauthorized,      ///< 401: a write without the configured bearer token
  kForbidden,         ///< 403: a Host the server does not answer to, a foreign Origin, a CORS preflight
  kNotFound,          ///< 404
  kMethodNotAllowed,  ///< 405
  kRequestTimeout,    ///< 408: the request did not arrive within the request timeout
  kConflict,          ///< 409: the resource is not in a state that allows this
  kLengthRequired,    ///< 411: a chunked request body (Content-Length is required)
  kPayloadTooLarge,   ///< 413: the body is over the limit
  kUriTooLong,        ///< 414: the request line is over 8 KiB
  kUnsupportedMediaType,  ///< 415: a body that is not application/json, or compressed
  kRangeNotSatisfiable,   ///< 416: a Range header that cannot be parsed
  kInvalidField,      ///< 422: valid JSON, invalid value (names the field)
  kHeaderTooLarge,    ///< 431: too many or too long header lines
  kInternal,          ///< 500: a bug, logged
  kNotImplemented,    ///< 501: the feature is not built in
  kUnavailable,       ///< 503: a limit (streams, queued jobs) is reached or the server is stopping
};

int HttpStatus(ErrorCode code);
/// "invalid_field", "not_found", ... as written in the body.
const char* ErrorCodeName(ErrorCode code);

class ApiError : public std::runtime_error {
 public:
  ApiError(ErrorCode code, const std::string& message, std::string field = "")
      : std::runtime_error(message), code_(code), field_(std::move(field)) {}
  ErrorCode code() const { return code_; }
  const std::string& field() const { return field_; }

 private:
  ErrorCode code_;
  std::string field_;
};

nlohmann::json ErrorBody(ErrorCode code, const std::string& message, const std::string& field = "");
/// `text` fit for an error message or a log line: valid UTF-8 kept, any other
/// byte and every control character written as \xNN, at most `max_bytes`.
std::string Printable(const std::string& text, size_t max_bytes = 1024);

/// The error code the library's own status `status` is answered with.
ErrorCode CodeForStatus(int status);

/// Sets the status and the JSON error body on `res`. Never throws on any
/// message bytes: message and field go through Printable().
void SendError(httplib::Response& res, ErrorCode code, const std::string& message, const std::string& field = "");

}  // namespace vt
