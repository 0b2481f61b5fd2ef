#pragma once
/// The API's errors over HTTP: the status of each code and the response
/// carrying the JSON body (the codes, ApiError and the body itself are
/// server/codec/error_json.h, which the CLI shares).
/// Handlers throw ApiError (or vt::ConfigError, which maps to invalid_field 422);
/// the route wrapper in server.cpp turns either into the response.
#include <string>

#include "server/codec/error_json.h"
#include "server/http/http_lib.h"

namespace vt {

int HttpStatus(ErrorCode code);

/// The message of every database_corrupt answer: what happened and the recovery.
inline constexpr const char* kDatabaseCorruptMessage =
    "the database file is damaged (SQLite reports it corrupt); retrying will not help: stop the server and restore "
    "a backup with vesseltune db restore (docs/deploy.md), after vesseltune db check on the file";

/// The error code the library's own status `status` is answered with.
ErrorCode CodeForStatus(int status);

/// Sets the status and the JSON error body on `res`. Never throws on any
/// message bytes: message and field go through Printable().
void SendError(httplib::Response& res, ErrorCode code, const std::string& message, const std::string& field = "");

}  // namespace vt
