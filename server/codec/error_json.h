#pragma once
/// The error of an API response or of a `vesseltune ... --json` command: one
/// enum of codes and one JSON body
/// {"error":{"code":"invalid_field","message":"...","field":"params.omega_11"}}
/// ("field" is null when no single field is at fault). Pure JSON: the HTTP
/// status of each code is the transport's (server/http/errors.h).
#include <optional>
#include <stdexcept>
#include <string>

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
  kDatabaseCorrupt,   ///< 500: the database file is damaged (SQLITE_CORRUPT/NOTADB): restore a backup
  kNotImplemented,    ///< 501: the feature is not built in
  kUnavailable,       ///< 503: a limit (streams, queued jobs) is reached or the server is stopping
};

/// "invalid_field", "not_found", ... as written in the body.
const char* ErrorCodeName(ErrorCode code);
/// The code written as `name` in a body (a server's answer read back); nullopt when unknown.
std::optional<ErrorCode> ErrorCodeFromName(const std::string& name);

/// An error with its code and the field at fault; thrown by route handlers
/// and by the CLI, turned into the body by whoever reports it.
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

}  // namespace vt
