#include "server/http/request.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "server/http/errors.h"

namespace vt {
namespace {

struct TooDeep {};

bool ParseStrictInteger(const std::string& text, long* out) {
  if (text.empty()) return false;
  const char* end = text.data() + text.size();
  const auto res = std::from_chars(text.data(), end, *out);
  return res.ec == std::errc() && res.ptr == end;
}

}  // namespace

json ParseJsonObjectBody(const httplib::Request& req) {
  if (req.body.empty()) throw ApiError(ErrorCode::kMalformedJson, "the request body is empty; a JSON object is expected");
  json body;
  try {
    // The callback sees the depth of every value as it is parsed: refusing deep
    // nesting here keeps a hostile body from costing more than its length.
    body = json::parse(req.body, [](int depth, json::parse_event_t, json&) {
      if (depth > kMaxJsonDepth) throw TooDeep{};
      return true;
    });
  } catch (const json::out_of_range&) {
    // 1e400 and the like: JSON allows the text, no double holds the value.
    throw ApiError(ErrorCode::kMalformedJson, "the body holds a number out of the range of a double");
  } catch (const json::exception& e) {
    throw ApiError(ErrorCode::kMalformedJson, std::string("the body is not valid JSON: ") + e.what());
  } catch (const TooDeep&) {
    throw ApiError(ErrorCode::kMalformedJson,
                   "the body nests deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  }
  if (!body.is_object()) {
    throw ApiError(ErrorCode::kInvalidField, std::string("must be a JSON object, got ") + body.type_name(), "body");
  }
  return body;
}

int64_t PathId(const httplib::Request& req, const std::string& what) {
  const std::string text = req.matches.size() > 1 ? std::string(req.matches[1]) : "";
  long id = 0;
  if (!ParseStrictInteger(text, &id) || id <= 0) throw ApiError(ErrorCode::kNotFound, "no " + what + " '" + text + "'");
  return id;
}

std::map<std::string, std::string> QueryParams(const httplib::Request& req) {
  std::map<std::string, std::string> out;
  for (const auto& [key, value] : req.params) out[key] = value;
  return out;
}

long QueryInteger(const httplib::Request& req, const std::string& name, long fallback, long lo, long hi) {
  if (!req.has_param(name.c_str())) return fallback;
  const std::string text = req.get_param_value(name.c_str());
  long v = 0;
  if (!ParseStrictInteger(text, &v) || v < lo || v > hi) {
    throw ApiError(ErrorCode::kBadRequest,
                   "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" + text + "'",
                   name);
  }
  return v;
}

std::optional<double> QueryNumber(const httplib::Request& req, const std::string& name) {
  if (!req.has_param(name.c_str())) return std::nullopt;
  const std::string text = req.get_param_value(name.c_str());
  char* end = nullptr;
  const double v = text.empty() ? 0.0 : std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) {
    throw ApiError(ErrorCode::kBadRequest, "must be a finite number, got '" + text + "'", name);
  }
  return v;
}

void RequireKnownParams(const httplib::Request& req, std::initializer_list<const char*> allowed) {
  for (const auto& [key, value] : req.params) {
    bool known = false;
    for (const char* a : allowed) known = known || key == a;
    if (!known) throw ApiError(ErrorCode::kBadRequest, "unknown query parameter", key);
  }
}

void SendJson(httplib::Response& res, const json& body, int status) {
  res.status = status;
  // replace: a stray invalid UTF-8 byte in stored text must not turn a read into a 500.
  res.set_content(body.dump(-1, ' ', false, json::error_handler_t::replace), "application/json");
}

}  // namespace vt
