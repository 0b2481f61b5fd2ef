#include "server/jobs/tuning_job.h"

#include "engine/controller_registry.h"
#include "server/store/run_storage.h"
#include "server/codec/tuning_json.h"
#include "server/store/tuning_store.h"

namespace vt {
namespace {

/// Stores and streams what the tuner reports, on the job's thread.
class ServerSink final : public TuningSink {
 public:
  ServerSink(db::Database& database, Job& job, const TuningSpec& spec) : db_(database), job_(job), spec_(spec) {}

  void OnBaseline(const EvaluationRecord& b) override {
    db_.SetJobResult(job_.id(), json{{"baseline", EvaluationToJson(b)}}.dump());
    job_.events().Append("baseline", json{{"objective", b.objective}, {"params", b.params}}.dump());
  }

  void OnStage(const std::string& stage, const std::string& algorithm, long end) override {
    job_.events().Append("stage", json{{"stage", stage}, {"algorithm", algorithm}, {"budget_end", end}}.dump());
  }

  void OnEvaluation(const EvaluationRecord& e, const TuningProgress& p) override {
    const db::NewEvaluation row = EvaluationRow(e);
    db_.AppendEvaluation(job_.id(), row);
    json event = json::parse(row.metrics_json);
    event["progress"] = ProgressToJson(p);
    job_.events().Append("evaluation", event.dump());
  }

  /// keep_runs "best": the best point's runs, one per scenario, stored and
  /// tagged with the job so the dashboard can open them.
  void OnBestRuns(const EvaluationRecord& best) override {
    ControllerConfig config;
    config.name = spec_.controller;
    config.params = best.params;
    for (const auto& [name, value] : spec_.fixed) config.params[name] = value;
    for (size_t i = 0; i < best.scenarios.size() && i < spec_.scenarios.size(); ++i) {
      SimResult result;
      result.record = best.scenarios[i].record;
      result.metrics = best.scenarios[i].metrics;
      best_runs_.push_back(StoreSimulation(db_, spec_.scenarios[i], config, result,
                                           {"tuning", "tuning-job-" + std::to_string(job_.id())}, "tuning best"));
    }
  }

  const std::vector<int64_t>& best_runs() const { return best_runs_; }

 private:
  db::Database& db_;
  Job& job_;
  const TuningSpec& spec_;
  std::vector<int64_t> best_runs_;
};

void RunJob(TuningJobs jobs, Job& job, const TuningSpec& spec, bool resume) {
  db::Database& database = jobs.db.Get();  // this worker thread's connection
  const int64_t id = job.id();
  if (job.ShouldStop()) {  // the server stopped before the job's turn came
    database.SetJobStatus(id, db::JobStatus::kInterrupted);
    job.SetState("interrupted");
    return;
  }
  TuneControl control;
  if (resume) LoadPriorEvaluations(database, *database.GetJob(id), control);
  ServerSink sink(database, job, spec);
  control.sink = &sink;
  control.cancel = &job.stop_flag();
  database.SetJobStatus(id, db::JobStatus::kRunning);

  TuningResult result;
  try {
    result = RunTuning(spec, control);
  } catch (const std::exception& e) {
    database.SetJobStatus(id, db::JobStatus::kFailed, {}, e.what());
    job.SetState("failed", e.what());
    return;
  }
  json stored = TuningResultToJson(result, id);
  stored["baseline"] = EvaluationToJson(result.baseline);
  stored["stop_reason"] = result.stop_reason;
  stored["best_runs"] = sink.best_runs();
  database.SetJobResult(id, stored.dump());
  if (result.status == TuningStatus::kDone) {
    database.SetJobStatus(id, db::JobStatus::kDone);
    job.SetState("done");
  } else if (job.cancel_requested()) {
    database.SetJobStatus(id, db::JobStatus::kCancelled);
    job.SetState("cancelled");
  } else {
    database.SetJobStatus(id, db::JobStatus::kInterrupted);
    job.SetState("interrupted");
  }
}

void Submit(TuningJobs jobs, int64_t id, TuningSpec spec, bool resume) {
  auto job = jobs.pool.Submit(id, "tuning", [jobs, spec = std::move(spec), resume](Job& j) { RunJob(jobs, j, spec, resume); });
  if (!job) {
    throw JobError(JobError::Kind::kUnavailable, "the tuning queue is full or the server is stopping; retry later");
  }
}

}  // namespace

int64_t SubmitTuningJob(TuningJobs jobs, const TuningSpec& spec, const std::string& label) {
  db::Database& database = jobs.db.Get();
  db::NewJob row;
  row.label = label;
  row.spec_json = TuningSpecToJson(spec).dump();
  const int64_t id = database.CreateJob(row);
  try {
    Submit(jobs, id, spec, false);
  } catch (const JobError&) {
    database.DeleteJob(id);
    throw;
  }
  return id;
}

void ResumeTuningJob(TuningJobs jobs, int64_t job_id) {
  db::Database& database = jobs.db.Get();
  const auto job = database.GetJob(job_id);
  if (!job) throw JobError(JobError::Kind::kNotFound, "no tuning job " + std::to_string(job_id));
  const db::JobStatus from[] = {db::JobStatus::kInterrupted};
  if (!database.SetJobStatus(job_id, db::JobStatus::kQueued, from)) {
    throw JobError(JobError::Kind::kConflict,
                   "only an interrupted job can be resumed; this one is " + std::string(db::ToString(job->status)),
                   "status");
  }
  try {
    Submit(jobs, job_id, TuningSpecFromJson(json::parse(job->spec_json)), true);
  } catch (...) {
    database.SetJobStatus(job_id, db::JobStatus::kInterrupted);
    throw;
  }
}

}  // namespace vt
