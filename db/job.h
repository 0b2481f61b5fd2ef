#pragma once
/// Tuning jobs and their evaluations as stored. The spec, parameters and
/// metrics are JSON text owned by the tuner and the server.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace db {

enum class JobStatus { kQueued, kRunning, kDone, kFailed, kCancelled, kInterrupted };

/// "queued", "running", "done", "failed", "cancelled", "interrupted".
std::string_view ToString(JobStatus s);
/// nullopt for an unknown name.
std::optional<JobStatus> JobStatusFromString(std::string_view s);
/// done, failed and cancelled: the job will not run again. interrupted can be resumed.
bool IsTerminal(JobStatus s);

struct JobRow {
  int64_t id{0};
  std::string label;              ///< e.g. "nightly"; may be empty
  std::string spec_json;
  JobStatus status{JobStatus::kQueued};
  std::string error;              ///< why it failed, empty otherwise
  std::string result_json;        ///< free result the tuner sets at the end (e.g. baseline), "" until then
  int64_t created_at_ms{0};
  std::optional<int64_t> started_at_ms;   ///< first time it became running
  std::optional<int64_t> finished_at_ms;  ///< when it reached done/failed/cancelled/interrupted
  int64_t updated_at_ms{0};
  int64_t evaluations{0};         ///< evaluations stored
  std::optional<double> best_objective;   ///< lowest objective so far
  std::string best_params_json;   ///< its parameters, "" when none
  std::optional<int64_t> best_index;      ///< its evaluation index
  std::optional<int64_t> best_run_id;     ///< its run when kept
  std::string owner;              ///< host|pid|start of the process that set it running
};

struct NewJob {
  std::string label;
  std::string spec_json{"{}"};
  JobStatus status{JobStatus::kQueued};
  std::optional<int64_t> created_at_ms;  ///< default: now
};

struct EvaluationRow {
  int64_t job_id{0};
  int64_t index{0};              ///< 0-based, unique within the job
  std::string params_json;
  double objective{0.0};
  std::string metrics_json;
  std::optional<int64_t> run_id; ///< the stored run when kept (keep_runs)
  int64_t created_at_ms{0};
};

struct NewEvaluation {
  int64_t index{0};
  std::string params_json{"{}"};
  double objective{0.0};         ///< must be finite (the tuner's penalty is finite)
  std::string metrics_json{"{}"};
  std::optional<int64_t> run_id; ///< an already stored run, if any
};

/// What AppendEvaluation did.
struct AppendResult {
  bool new_best{false};          ///< the objective is strictly the lowest so far
  int64_t evaluations{0};        ///< evaluations stored after this one
  std::optional<int64_t> run_id; ///< the run stored with it, if one was given
};

}  // namespace db
