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
  kNotFound,          ///< 404
  kMethodNotAllowed,  ///< 405
  kConflict,          ///< 409: the resource is not in a state that allows this
  kPayloadTooLarge,   ///< 413: the body is over the limit
  kInvalidField,      ///< 422: valid JSON, invalid value (names the field)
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
/// Sets the status and the JSON error body on `res`.
void SendError(httplib::Response& res, ErrorCode code, const std::string& message, const std::string& field = "");

}  // namespace vt
