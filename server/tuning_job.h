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

#include "http_context.h"
#include "tuning/tuner.h"

namespace vt {

/// Creates the job row (queued) and submits it; the job id. ApiError 503 when
/// the pool's queue is full (nothing stays stored then).
int64_t SubmitTuningJob(ApiContext& ctx, const TuningSpec& spec, const std::string& label);
/// Queues an interrupted job again (409 unless interrupted, 503 when full).
void ResumeTuningJob(ApiContext& ctx, int64_t job_id);

}  // namespace vt
