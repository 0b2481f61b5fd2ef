#pragma once
/// Reading a request: the JSON body (400 when it is not JSON, with NaN and
/// Infinity literals refused as JSON itself refuses them; nesting capped),
/// path ids and query values (400 naming the parameter).
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "server/http/http_lib.h"

#include "server/codec/json_io.h"

namespace vt {

/// Deeper JSON is refused (400) before it is built.
inline constexpr int kMaxJsonDepth = 64;

/// The body as a JSON object; ApiError(kMalformedJson) when it is not JSON,
/// ApiError(kInvalidField, field "body") when it is JSON but not an object.
json ParseJsonObjectBody(const httplib::Request& req);

/// The id captured by the route regex; ApiError(kNotFound) naming `what` when
/// it is not a positive integer (no such resource can exist).
int64_t PathId(const httplib::Request& req, const std::string& what);

/// All query parameters (the last value when one is repeated).
std::map<std::string, std::string> QueryParams(const httplib::Request& req);

/// An integer query value in [lo, hi], or `fallback` when absent; ApiError(kBadRequest, name).
long QueryInteger(const httplib::Request& req, const std::string& name, long fallback, long lo, long hi);
/// A finite decimal query parameter, or nullopt when absent; else 400 naming it.
std::optional<double> QueryNumber(const httplib::Request& req, const std::string& name);

/// Fails with ApiError(kBadRequest) naming the first parameter not in `allowed`.
void RequireKnownParams(const httplib::Request& req, std::initializer_list<const char*> allowed);

/// A 201/200 JSON response.
void SendJson(httplib::Response& res, const json& body, int status = 200);

}  // namespace vt
