#pragma once
/// The lifecycle of a tuning job, the one that both the server's job pool
/// (POST /api/tunings, /resume) and `vesseltune tune --db` run: the job row,
/// its status kept in step
///   queued -> running -> done | failed | cancelled
///                     -> interrupted (stopped without a cancel: resumable),
/// every evaluation stored as it completes (with the best so far, one
/// transaction each), the best point's runs stored when the spec keeps them
/// (keep_runs "best"), and the result JSON. A resumed job replays its stored
/// evaluations (the tuner's replay), so none is lost or counted twice.
/// Refusals are JobError; HTTP routes map them to statuses.
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "db/database.h"
#include "server/codec/scenario_catalog.h"
#include "server/jobs/job_error.h"
#include "server/jobs/job_pool.h"
#include "tuning/tuner.h"

namespace vt {

/// What a running job reports besides the database: the server's event log,
/// the CLI's progress output.
class TuningJobObserver {
 public:
  virtual ~TuningJobObserver() = default;
  virtual void OnBaseline(const EvaluationRecord&) {}
  virtual void OnStage(const std::string& /*stage*/, const std::string& /*algorithm*/, long /*budget_end*/) {}
  virtual void OnEvaluation(const EvaluationRecord&, const TuningProgress&) {}
  /// A resumed job: how many stored evaluations the tuner replays.
  virtual void OnReplay(size_t /*stored*/) {}
  /// The status the job ends in (`error` for failed).
  virtual void OnStatus(db::JobStatus /*status*/, const std::string& /*error*/) {}
};

struct TuningJobRun {
  int64_t id{0};
  ResolvedTuning tuning;                         ///< checked once, by whoever made the job
  bool resume{false};                            ///< replay the stored evaluations first
  const std::atomic<bool>* stop{nullptr};        ///< polled between evaluations
  std::function<bool()> cancelled;               ///< true once stopped: the job ends cancelled, else interrupted
  TuningJobObserver* observer{nullptr};
  TaskEvaluator* evaluator{nullptr};             ///< where the simulations run (nullptr: the spec's threads here)
};

struct TuningJobOutcome {
  db::JobStatus status{db::JobStatus::kFailed};
  TuningResult result;
  nlohmann::json result_json;  ///< as stored in the job row (and returned by GET /api/tunings/{id})
  std::string error;           ///< why it failed
};

/// The job row for `spec` (queued); its id.
int64_t CreateTuningJob(const db::Writer& store, const TuningSpec& spec, const std::string& label);

/// An interrupted job made queued again; its row (with the stored spec).
/// JobError kNotFound, or kConflict (field "status") unless it is interrupted.
db::JobRow ClaimTuningJobForResume(const db::Writer& store, int64_t job_id);

/// Runs the job on this thread to its end: done, cancelled, interrupted or
/// failed (the tuner's error in `error`), each recorded. An EvaluatorLost
/// (a lost MPI worker) ends it interrupted, with the reason in `error`. Without a database
/// (`vesseltune tune` without --db) it runs and reports the same, storing nothing.
/// Every write (status, evaluations, best runs, result) goes through `store`:
/// on the server its writer queue; the rows and the best runs' series are
/// built and encoded on this thread first, so the writer only writes.
TuningJobOutcome RunTuningJob(const db::Writer* store, const TuningJobRun& run);

/// Where the server's tuning jobs run and are stored (reads on a connection
/// per thread, every write through the pool's writer queue).
struct TuningJobs {
  db::DatabasePool& db;
  JobPool& pool;
};

/// Creates the job row and submits it to the pool; the job id. JobError
/// kUnavailable when the pool's queue is full (nothing stays stored then).
int64_t SubmitTuningJob(TuningJobs jobs, const ResolvedTuning& tuning, const std::string& label);
/// Queues an interrupted job again (JobError kNotFound, kConflict unless
/// interrupted, kUnavailable when the queue is full). Its stored spec's
/// scenario names resolve in `scenarios`.
void ResumeTuningJob(TuningJobs jobs, int64_t job_id, const ScenarioCatalog& scenarios);

}  // namespace vt
