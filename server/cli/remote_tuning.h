#pragma once
/// The client side of a tuning job run by a vesseltune server: submit a spec to
/// POST /api/tunings, follow GET /api/tunings/{id}/events (Server-Sent Events)
/// to the job's final state, read the stored result. `vesseltune tune
/// --server` and `vesseltune nightly` are built on it, so a nightly job behaves
/// like a local `tune` (same output and exit codes) while only the server
/// writes the database.
#include <ctime>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/cli/tune_progress.h"

namespace vt {

struct RemoteServer {
  std::string url;    ///< e.g. http://server:8080
  std::string token;  ///< Bearer token for writes (empty: none)
};

struct RemoteTuningOutcome {
  std::string status;    ///< the job's final status: done, failed, cancelled, interrupted
  std::string error;     ///< the job's error, if any
  nlohmann::json result; ///< {"best":{objective,params},"baseline":{objective},"evaluations","seconds","id"}
};

/// Submits `spec` (with `label`), follows the job to its end with its progress
/// shown on `progress` and returns its outcome. Throws ConfigError("spec...")
/// for a spec the server rejects (422/400), ApiError with the server's code
/// for any other refusal, and ApiError kUnavailable when the server cannot be
/// reached or goes away before the job ends.
RemoteTuningOutcome RunRemoteTuning(const RemoteServer& server, nlohmann::json spec, const std::string& label,
                                    TuneProgress& progress);

/// GET `path` (with `params`) from the server as JSON, with the same errors.
nlohmann::json GetServerJson(const RemoteServer& server, const std::string& path,
                             const std::vector<std::pair<std::string, std::string>>& params = {});

/// POST (body) or DELETE (no body) `path` on the server; the answer as JSON
/// (null for 204) when its status is `expected`, else the errors as above.
nlohmann::json SendServerJson(const RemoteServer& server, const std::string& method, const std::string& path,
                              const nlohmann::json* body, int expected);

/// When the latest job with `label` was submitted (nullopt: none yet).
std::optional<std::time_t> LatestJobTime(const RemoteServer& server, const std::string& label);

/// "2026-03-10T02:00:00.000Z" -> seconds since the epoch; nullopt when malformed.
std::optional<std::time_t> ParseUtcTimestamp(const std::string& text);

/// Prints an outcome like `vesseltune tune` does and returns its exit status:
/// 0 done, 4 done but worse than `fail_if_worse_than`, 1 otherwise.
int ReportRemoteOutcome(const RemoteTuningOutcome& outcome, bool as_json, std::optional<double> fail_if_worse_than);

}  // namespace vt
