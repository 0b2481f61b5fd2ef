// Tuning jobs: start and resume (on the worker pool, server/jobs/tuning_job.h), cancel,
// listing, state, evaluations, and live events from the job pool.
#include <charconv>

#include "db/errors.h"
#include "engine/config_error.h"
#include "engine/scenario.h"
#include "server/http/errors.h"
#include "server/http/routes/routes.h"
#include "server/http/request.h"
#include "server/codec/run_request.h"
#include "server/jobs/tuning_job.h"
#include "server/store/tuning_job_json.h"
#include "server/codec/tuning_json.h"
#include "server/codec/tuning_request.h"
#include "tuning/ensemble.h"

namespace vt {
namespace {

db::JobRow RequireJob(ApiContext& ctx, int64_t id) {
  auto job = ctx.db.Get().GetJob(id);
  if (!job) throw ApiError(ErrorCode::kNotFound, "no tuning job " + std::to_string(id));
  return *job;
}

/// The n-th path match as an index in [0, count), else 404 naming it.
int PathIndex(const Request& req, size_t n, const std::string& what, long count) {
  const std::string text = req.matches.size() > n ? std::string(req.matches[n]) : "";
  long v = -1;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty() || v < 0 || v >= count) {
    throw ApiError(ErrorCode::kNotFound, "no " + what + " '" + text + "' (there are " + std::to_string(count) + ")");
  }
  return static_cast<int>(v);
}

}  // namespace

void HandleCreateTuning(ApiContext& ctx, const Request& req, Response& res) {
  // Checked and resolved here, once: the worker runs what was resolved.
  const TuningRequest request = TuningRequestFromJson(ParseJsonObjectBody(req), ctx.scenarios);
  ctx.step_budget.CheckEvaluation(request.tuning.spec);
  const int64_t id = SubmitTuningJob({ctx.db, ctx.jobs}, request.tuning, request.label);
  res.set_header("Location", "/api/tunings/" + std::to_string(id));
  SendJson(res, TuningJobToJson(RequireJob(ctx, id)), 202);
}

void HandleListTunings(ApiContext& ctx, const Request& req, Response& res) {
  const db::JobQuery query = db::JobQuery::FromParams(QueryParams(req));
  const db::Page<db::JobRow> page = ctx.db.Get().ListJobs(query);
  json items = json::array();
  for (const db::JobRow& job : page.items) items.push_back(TuningJobToJson(job));
  SendJson(res, {{"items", items}, {"next_cursor", page.next_cursor.empty() ? json() : json(page.next_cursor)}});
}

void HandleGetTuning(ApiContext& ctx, const Request& req, Response& res) {
  SendJson(res, TuningJobToJson(RequireJob(ctx, PathId(req, "tuning job"))));
}

void HandleListEvaluations(ApiContext& ctx, const Request& req, Response& res) {
  RequireKnownParams(req, {"limit", "cursor"});
  const int64_t id = PathId(req, "tuning job");
  RequireJob(ctx, id);
  const long limit = QueryInteger(req, "limit", db::kDefaultPageSize, 1, db::kMaxPageSize);
  const std::string cursor = req.has_param("cursor") ? req.get_param_value("cursor") : "";
  const auto page = ctx.db.Get().ListEvaluations(id, static_cast<int>(limit), cursor);
  json items = json::array();
  for (const db::EvaluationRow& e : page.items) items.push_back(StoredEvaluationToJson(e));
  SendJson(res, {{"items", items}, {"next_cursor", page.next_cursor.empty() ? json() : json(page.next_cursor)}});
}

void HandleTuningEvents(ApiContext& ctx, const Request& req, Response& res) {
  RequireKnownParams(req, {"after"});
  const int64_t id = PathId(req, "tuning job");
  std::shared_ptr<Job> live = ctx.jobs.Find(id);
  std::shared_ptr<const EventLog> log;
  if (live) {
    log = std::shared_ptr<const EventLog>(live, &live->events());
  } else {
    // Not running in this process: its stored state is the one event, then the stream ends.
    const db::JobRow job = RequireJob(ctx, id);
    auto stored = std::make_shared<EventLog>();
    stored->Append("state", json({{"id", id}, {"state", std::string(db::ToString(job.status))}}).dump());
    stored->Close();
    log = stored;
  }
  ServeEventStream(log, ctx.streams, {ctx.options.heartbeat_ms, &ctx.stopping}, req, res);
}

void HandleCancelTuning(ApiContext& ctx, const Request& req, Response& res) {
  const int64_t id = PathId(req, "tuning job");
  const db::JobRow job = RequireJob(ctx, id);
  if (db::IsTerminal(job.status)) {
    throw ApiError(ErrorCode::kConflict, "the job is already " + std::string(db::ToString(job.status)), "status");
  }
  if (std::shared_ptr<Job> live = ctx.jobs.Find(id); live && !live->Finished()) {
    live->RequestCancel();  // the job stops within one evaluation and records `cancelled` itself
    SendJson(res, {{"id", id}, {"status", "cancelling"}}, 202);
    return;
  }
  // Queued or interrupted with nothing running it here: cancelled at once.
  const db::JobStatus from[] = {db::JobStatus::kQueued, db::JobStatus::kInterrupted};
  bool cancelled = false;
  ctx.db.Write([&](db::Database& writer) { cancelled = writer.SetJobStatus(id, db::JobStatus::kCancelled, from); });
  if (!cancelled) {
    throw ApiError(ErrorCode::kConflict, "the job changed state meanwhile; read it again", "status");
  }
  SendJson(res, {{"id", id}, {"status", "cancelled"}}, 202);
}

void HandleResumeTuning(ApiContext& ctx, const Request& req, Response& res) {
  const int64_t id = PathId(req, "tuning job");
  ResumeTuningJob({ctx.db, ctx.jobs}, id, ctx.scenarios);
  SendJson(res, TuningJobToJson(RequireJob(ctx, id)), 202);
}

void HandleGetEnsembleSample(ApiContext& ctx, const Request& req, Response& res) {
  RequireKnownParams(req, {"held_out"});
  const db::JobRow job = RequireJob(ctx, PathId(req, "tuning job"));
  // The stored spec is what the job ran: its ensembles draw the same samples.
  const TuningSpec spec = TuningSpecFromJson(json::parse(job.spec_json), ctx.scenarios);
  const int k = PathIndex(req, 2, "ensemble", static_cast<long>(spec.ensembles.size()));
  ScenarioEnsemble e = spec.ensembles[k];
  const std::string held_out = req.has_param("held_out") ? req.get_param_value("held_out") : "false";
  if (held_out != "true" && held_out != "false") {
    throw ConfigError("held_out", "must be true or false, got '" + held_out + "'");
  }
  if (held_out == "true") e = HeldOut(e);
  const int i = PathIndex(req, 3, "sample", e.samples);
  SendJson(res, ScenarioToJson(DrawSample(e, i)));
}

}  // namespace vt
