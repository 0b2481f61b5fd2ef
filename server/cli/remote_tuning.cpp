#include "server/cli/remote_tuning.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "engine/config_error.h"
#include "server/cli/server_url.h"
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

std::string Unreachable(const RemoteServer& server, httplib::Error e) {
  return "cannot reach the server at " + server.url + ": " + httplib::to_string(e);
}

/// The server's error body {"error":{code,message,field}} as a ConfigError or runtime_error.
[[noreturn]] void ThrowServerError(int status, const std::string& body, const std::string& what) {
  const json j = json::parse(body, nullptr, false);
  std::string message = "HTTP " + std::to_string(status), field;
  if (j.is_object() && j.contains("error") && j["error"].is_object()) {
    message = j["error"].value("message", message);
    if (j["error"].contains("field") && j["error"]["field"].is_string()) field = j["error"]["field"];
  }
  if ((status == 400 || status == 422) && !field.empty()) throw ConfigError("spec." + field, message);
  throw std::runtime_error(what + " failed (HTTP " + std::to_string(status) + "): " + message);
}

json GetJson(httplib::Client& client, const RemoteServer& server, const std::string& path,
             const httplib::Params& params = {}) {
  auto res = client.Get(ApiPath(server, path), params, AuthHeaders(server));
  if (!res) throw std::runtime_error(Unreachable(server, res.error()));
  if (res->status != 200) ThrowServerError(res->status, res->body, "GET " + path);
  return json::parse(res->body);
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

RemoteTuningOutcome RunRemoteTuning(const RemoteServer& server, json spec, const std::string& label) {
  httplib::Client client = MakeClient(server);
  if (!label.empty()) spec["label"] = label;
  auto res = client.Post(ApiPath(server, "/api/tunings"), AuthHeaders(server), spec.dump(), "application/json");
  if (!res) throw std::runtime_error(Unreachable(server, res.error()));
  if (res->status != 202) ThrowServerError(res->status, res->body, "submitting the tuning job");
  const int64_t id = json::parse(res->body).at("id").get<int64_t>();
  std::fprintf(stderr, "tune: job %lld on %s\n", static_cast<long long>(id), server.url.c_str());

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
        const json e = json::parse(payload, nullptr, false);
        if (!e.is_object()) return;
        if (type == "state") {
          const std::string state = e.value("state", "");
          std::fprintf(stderr, "tune: job %lld is %s\n", static_cast<long long>(id), state.c_str());
          if (IsFinal(state)) final_state = state;
        } else if (type == "baseline") {
          std::fprintf(stderr, "tune: baseline (defaults) objective %.6g\n", e.value("objective", std::nan("")));
        } else if (type == "evaluation" && e.contains("progress")) {
          const json& p = e["progress"];
          const long done = p.value("done", 0L), budget = p.value("budget", 0L);
          if (budget > 0 && (done % std::max<long>(1, budget / 20) == 0 || done == budget)) {
            std::fprintf(stderr, "tune: %ld/%ld evaluations, best %.6g, %.1f s, eta %.0f s\n", done, budget,
                         p.value("best_objective", std::nan("")), p.value("elapsed_seconds", 0.0),
                         p.value("eta_seconds", 0.0));
          }
        }
      });
      return true;
    });
    if (!stream && final_state.empty()) {
      throw std::runtime_error("lost the server at " + server.url + " while following job " + std::to_string(id) +
                               " (" + httplib::to_string(stream.error()) + "); the job is interrupted there and can "
                               "be resumed with POST /api/tunings/" + std::to_string(id) + "/resume");
    }
    if (stream && stream->status != 200) ThrowServerError(stream->status, stream->body, "following the job");
  }
  if (final_state.empty()) {
    throw std::runtime_error("the event stream of job " + std::to_string(id) + " ended before the job did");
  }

  const json job = GetJson(client, server, "/api/tunings/" + std::to_string(id));
  RemoteTuningOutcome out;
  out.status = job.value("status", final_state);
  if (job.contains("error") && job["error"].is_string()) out.error = job["error"];
  out.result = job.contains("result") && job["result"].is_object() ? job["result"] : json::object();
  out.result["id"] = id;
  if (!out.result.contains("best") && job.contains("best")) out.result["best"] = job["best"];
  if (!out.result.contains("evaluations")) out.result["evaluations"] = job.value("evaluations", 0L);
  if (!out.result.contains("seconds")) out.result["seconds"] = job.value("elapsed_s", 0.0);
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
    std::fprintf(stderr, "tune: job %s ended %s%s%s\n", r.value("id", json()).dump().c_str(), outcome.status.c_str(),
                 outcome.error.empty() ? "" : ": ", outcome.error.c_str());
    return 1;
  }
  const bool has_best = r.contains("best") && r["best"].is_object() && r["best"].contains("objective");
  const double best = has_best ? r["best"]["objective"].get<double>() : std::nan("");
  if (as_json) {
    std::cout << r.dump() << "\n";
  } else {
    std::printf("job %s: %s evaluations in %.1f s\n", r["id"].dump().c_str(), r.value("evaluations", json()).dump().c_str(),
                r.value("seconds", 0.0));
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
