#include "server/cli/remote_tuning.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <type_traits>

#include "engine/config_error.h"
#include "server/cli/failure.h"
#include "server/cli/server_url.h"
#include "server/cli/transport_error.h"
#include "server/codec/error_json.h"
#include "server/http/errors.h"
#include "server/http/http_lib.h"

namespace vt {
namespace {

using nlohmann::json;

/// `path` under the server's URL (a proxy may publish it under a path prefix).
std::string ApiPath(const RemoteServer& server, const std::string& path) {
  return ParseServerUrl(server.url, "--server").Path(path);
}

httplib::Client MakeClient(const RemoteServer& server) {
  httplib::Client client(ParseServerUrl(server.url, "--server").origin);
  if (!client.is_valid()) throw ConfigError("--server", "not an http://host:port URL: '" + server.url + "'");
  client.set_connection_timeout(5, 0);
  client.set_read_timeout(60, 0);  // the event stream sends a heartbeat every 10 s
  client.set_keep_alive(false);
  return client;
}

httplib::Headers AuthHeaders(const RemoteServer& server) {
  httplib::Headers h;
  if (!server.token.empty()) h.emplace("Authorization", "Bearer " + server.token);
  return h;
}

[[noreturn]] void ThrowUnreachable(const RemoteServer& server, httplib::Error e) {
  throw ApiError(ErrorCode::kUnavailable, "cannot reach the server at " + server.url + ": " + TransportErrorReason(e),
                 "--server");
}

/// The server's error body {"error":{code,message,field}} as a ConfigError
/// (a field of the spec) or an ApiError keeping the server's code.
[[noreturn]] void ThrowServerError(int status, const std::string& body, const std::string& what) {
  const json j = json::parse(body, nullptr, false);
  std::string message = "HTTP " + std::to_string(status), field;
  ErrorCode code = CodeForStatus(status);
  if (j.is_object() && j.contains("error") && j["error"].is_object()) {
    const json& e = j["error"];
    if (e.contains("message") && e["message"].is_string()) message = e["message"];
    if (e.contains("field") && e["field"].is_string()) field = e["field"];
    if (e.contains("code") && e["code"].is_string()) code = ErrorCodeFromName(e["code"]).value_or(code);
  }
  if ((status == 400 || status == 422) && !field.empty()) throw ConfigError("spec." + field, message);
  throw ApiError(code, what + " failed (HTTP " + std::to_string(status) + "): " + message, field);
}

json GetJson(httplib::Client& client, const RemoteServer& server, const std::string& path,
             const httplib::Params& params = {}) {
  auto res = client.Get(ApiPath(server, path), params, AuthHeaders(server));
  if (!res) ThrowUnreachable(server, res.error());
  if (res->status != 200) ThrowServerError(res->status, res->body, "GET " + path);
  json j = json::parse(res->body, nullptr, false);
  if (!j.is_object()) {
    throw ApiError(ErrorCode::kUnavailable, "GET " + path + " on " + server.url + " did not answer a JSON object",
                   "--server");
  }
  return j;
}

/// Parses "event: X\ndata: Y\n\n" blocks as they arrive.
class EventParser {
 public:
  template <typename F>
  void Feed(const char* data, size_t n, F&& on_event) {
    buffer_.append(data, n);
    size_t end;
    while ((end = buffer_.find("\n\n")) != std::string::npos) {
      std::string type = "message", payload;
      size_t pos = 0;
      const std::string block = buffer_.substr(0, end);
      buffer_.erase(0, end + 2);
      while (pos <= block.size()) {
        size_t nl = block.find('\n', pos);
        if (nl == std::string::npos) nl = block.size();
        const std::string line = block.substr(pos, nl - pos);
        if (line.rfind("event:", 0) == 0) type = Trim(line.substr(6));
        else if (line.rfind("data:", 0) == 0) payload += Trim(line.substr(5));
        pos = nl + 1;
      }
      if (!payload.empty()) on_event(type, payload);
    }
  }

 private:
  static std::string Trim(std::string s) {
    if (!s.empty() && s.front() == ' ') s.erase(0, 1);
    return s;
  }
  std::string buffer_;
};

bool IsFinal(const std::string& state) {
  return state == "done" || state == "failed" || state == "cancelled" || state == "interrupted";
}

/// The server's bytes are not trusted to have the documented types: a field
/// of another type reads as the fallback.
template <typename T>
T Field(const json& j, const char* key, T fallback) {
  if (!j.is_object() || !j.contains(key)) return fallback;
  const json& v = j[key];
  if constexpr (std::is_same_v<T, std::string>) {
    return v.is_string() ? v.get<std::string>() : fallback;
  } else {
    return v.is_number() ? v.get<T>() : fallback;
  }
}

TuneProgressPoint ProgressPointFromJson(const json& p) {
  TuneProgressPoint point;
  point.done = Field(p, "done", 0L);
  point.budget = Field(p, "budget", 0L);
  point.best_index = Field(p, "best_index", -1L);
  point.best_objective = Field(p, "best_objective", std::nan(""));
  point.elapsed_seconds = Field(p, "elapsed_seconds", 0.0);
  point.eta_seconds = Field(p, "eta_seconds", 0.0);
  point.stage = Field(p, "stage", std::string());
  return point;
}

/// One event of the job's stream (GET /api/tunings/{id}/events) shown on
/// `progress`; a final state is kept in `final_state`.
void ShowEvent(const std::string& type, const json& e, int64_t id, TuneProgress& progress, std::string& final_state) {
  if (!e.is_object()) return;
  if (type == "state") {
    const std::string state = Field(e, "state", std::string());
    progress.Message("tune: job " + std::to_string(id) + " is " + state);
    if (IsFinal(state)) final_state = state;
  } else if (type == "baseline") {
    progress.Baseline(Field(e, "objective", std::nan("")));
  } else if (type == "stage") {
    progress.Stage(Field(e, "stage", std::string()), Field(e, "algorithm", std::string()), Field(e, "budget_end", 0L));
  } else if (type == "evaluation" && e.contains("progress")) {
    const TuneProgressPoint point = ProgressPointFromJson(e["progress"]);
    if (point.budget > 0) progress.Evaluation(point);
  }
}

/// The finished job as GET /api/tunings/{id} has it: its status, error and result.
RemoteTuningOutcome ReadOutcome(httplib::Client& client, const RemoteServer& server, int64_t id,
                                const std::string& final_state) {
  const json job = GetJson(client, server, "/api/tunings/" + std::to_string(id));
  RemoteTuningOutcome out;
  out.status = Field(job, "status", final_state);
  out.error = Field(job, "error", std::string());
  out.result = job.contains("result") && job["result"].is_object() ? job["result"] : json::object();
  out.result["id"] = id;
  if (!out.result.contains("best") && job.contains("best")) out.result["best"] = job["best"];
  if (!out.result.contains("evaluations")) out.result["evaluations"] = Field(job, "evaluations", 0L);
  if (!out.result.contains("seconds")) out.result["seconds"] = Field(job, "elapsed_s", 0.0);
  return out;
}

}  // namespace

std::optional<std::time_t> ParseUtcTimestamp(const std::string& text) {
  std::tm tm{};
  int millis = 0;
  if (std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d.%3dZ", &tm.tm_year, &tm.tm_mon, &tm.tm_mday, &tm.tm_hour,
                  &tm.tm_min, &tm.tm_sec, &millis) < 6) {
    return std::nullopt;
  }
  tm.tm_year -= 1900;
  tm.tm_mon -= 1;
  return timegm(&tm);
}

json GetServerJson(const RemoteServer& server, const std::string& path,
                   const std::vector<std::pair<std::string, std::string>>& params) {
  httplib::Client client = MakeClient(server);
  httplib::Params query;
  for (const auto& [k, v] : params) query.emplace(k, v);
  return GetJson(client, server, path, query);
}

json SendServerJson(const RemoteServer& server, const std::string& method, const std::string& path,
                    const json* body, int expected) {
  httplib::Client client = MakeClient(server);
  auto res = method == "DELETE" ? client.Delete(ApiPath(server, path), AuthHeaders(server))
                                : client.Post(ApiPath(server, path), AuthHeaders(server), body ? body->dump() : "{}",
                                              "application/json");
  if (!res) ThrowUnreachable(server, res.error());
  if (res->status != expected) ThrowServerError(res->status, res->body, method + " " + path);
  return res->body.empty() ? json() : json::parse(res->body, nullptr, false);
}

RemoteTuningOutcome RunRemoteTuning(const RemoteServer& server, json spec, const std::string& label,
                                    TuneProgress& progress) {
  httplib::Client client = MakeClient(server);
  if (!label.empty()) spec["label"] = label;
  auto res = client.Post(ApiPath(server, "/api/tunings"), AuthHeaders(server), spec.dump(), "application/json");
  if (!res) ThrowUnreachable(server, res.error());
  if (res->status != 202) ThrowServerError(res->status, res->body, "submitting the tuning job");
  const int64_t id = Field(json::parse(res->body, nullptr, false), "id", int64_t{0});
  if (id <= 0) throw ApiError(ErrorCode::kUnavailable, "the server's answer names no job id", "--server");
  progress.Message("tune: job " + std::to_string(id) + " on " + server.url);

  std::string final_state;
  EventParser parser;
  long last_event_id = 0;
  // A stream can end early (the server restarted its stream, a proxy timed
  // out): reconnect from the last event seen while the server is there.
  for (int attempt = 0; attempt < 3 && final_state.empty(); ++attempt) {
    httplib::Headers headers = AuthHeaders(server);
    const std::string path = ApiPath(server, "/api/tunings/") + std::to_string(id) + "/events?after=" + std::to_string(last_event_id);
    auto stream = client.Get(path.c_str(), headers, [&](const char* data, size_t n) {
      parser.Feed(data, n, [&](const std::string& type, const std::string& payload) {
        ++last_event_id;
        ShowEvent(type, json::parse(payload, nullptr, false), id, progress, final_state);
      });
      return true;
    });
    if (!stream && final_state.empty()) {
      throw ApiError(ErrorCode::kUnavailable, "lost the server at " + server.url + " while following job " + std::to_string(id) +
                               " (" + TransportErrorReason(stream.error()) + "); the job is interrupted there and can "
                               "be resumed with POST /api/tunings/" + std::to_string(id) + "/resume",
                     "--server");
    }
    if (stream && stream->status != 200) ThrowServerError(stream->status, stream->body, "following the job");
  }
  if (final_state.empty()) {
    throw ApiError(ErrorCode::kUnavailable,
                   "the event stream of job " + std::to_string(id) + " ended before the job did", "--server");
  }

  RemoteTuningOutcome out = ReadOutcome(client, server, id, final_state);
  const json reason = out.result.value("stop_reason", json());
  progress.Finish(reason.is_string() ? reason.get<std::string>() : "");
  return out;
}

std::optional<std::time_t> LatestJobTime(const RemoteServer& server, const std::string& label) {
  httplib::Client client = MakeClient(server);
  const json page = GetJson(client, server, "/api/tunings", {{"limit", "1"}, {"label", label}});
  if (!page.contains("items") || page["items"].empty()) return std::nullopt;
  return ParseUtcTimestamp(page["items"][0].value("created_at", ""));
}

int ReportRemoteOutcome(const RemoteTuningOutcome& outcome, bool as_json, std::optional<double> fail_if_worse_than) {
  const json& r = outcome.result;
  if (outcome.status != "done") {
    // As a local job that fails: one line, the API's error body with --json.
    Failure f;
    f.code = outcome.status == "failed" ? ErrorCode::kInternal : ErrorCode::kUnavailable;
    f.message = "job " + r.value("id", json()).dump() + " ended " + outcome.status +
                (outcome.error.empty() ? "" : ": " + outcome.error);
    ReportFailure("tune", f, as_json);
    return 1;
  }
  const bool has_best = r.contains("best") && r["best"].is_object() && r["best"].contains("objective");
  const double best = has_best ? r["best"]["objective"].get<double>() : std::nan("");
  if (as_json) {
    std::cout << r.dump() << "\n";
  } else {
    const json reason = r.value("stop_reason", json());
    std::printf("job %s: %s evaluations in %.1f s%s\n", r["id"].dump().c_str(),
                r.value("evaluations", json()).dump().c_str(), r.value("seconds", 0.0),
                reason.is_string() ? (" (" + reason.get<std::string>() + ")").c_str() : "");
    if (r.contains("baseline") && r["baseline"].is_object()) {
      std::printf("  baseline (defaults) objective %.6g\n", r["baseline"].value("objective", std::nan("")));
    }
    if (has_best) {
      std::printf("  best objective %.6g\n", best);
      if (r["best"].contains("params") && r["best"]["params"].is_object()) {
        for (const auto& [k, v] : r["best"]["params"].items()) std::printf("    %s = %s\n", k.c_str(), v.dump().c_str());
      }
    }
  }
  if (fail_if_worse_than && !(best <= *fail_if_worse_than)) {
    std::fprintf(stderr, "tune: best objective %.6g is worse than --fail-if-worse-than %.6g\n", best, *fail_if_worse_than);
    return 4;
  }
  return 0;
}

}  // namespace vt
