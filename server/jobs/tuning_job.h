#pragma once
/// A tuning job as the server runs it on its worker pool (POST /api/tunings,
/// /resume): the tuner (tuning/tuner.h) with every evaluation stored as it
/// completes (with the best so far, one transaction each), pushed to the job's
/// events (one "evaluation" per evaluation, "stage" per stage, "state" per
/// state change), and the database status kept in step:
///   queued -> running -> done | failed | cancelled (POST .../cancel)
///                     -> interrupted (server stop: evaluations kept, resumable).
/// A resumed job replays its stored evaluations (the tuner's replay), so none
/// is lost or counted twice.
#include <cstdint>

#include "db/database.h"
#include "server/jobs/job_error.h"
#include "server/jobs/job_pool.h"
#include "tuning/tuner.h"

namespace vt {

/// Where tuning jobs run and are stored (a connection per thread).
struct TuningJobs {
  db::DatabasePool& db;
  JobPool& pool;
};

/// Creates the job row (queued) and submits it; the job id. JobError
/// kUnavailable when the pool's queue is full (nothing stays stored then).
int64_t SubmitTuningJob(TuningJobs jobs, const TuningSpec& spec, const std::string& label);
/// Queues an interrupted job again (JobError kNotFound, kConflict unless
/// interrupted, kUnavailable when full).
void ResumeTuningJob(TuningJobs jobs, int64_t job_id);

}  // namespace vt
