#include "server/jobs/tuning_job.h"

#include "engine/controller_registry.h"
#include "server/codec/tuning_json.h"
#include "server/store/run_storage.h"
#include "server/store/tuning_store.h"

namespace vt {
namespace {

/// Stores what the tuner reports (when there is a database), on the job's
/// thread, and passes it on to the observer.
class StoringSink final : public TuningSink {
 public:
  StoringSink(db::Database* database, const TuningJobRun& run) : db_(database), run_(run) {}

  void OnBaseline(const EvaluationRecord& b) override {
    if (db_) db_->SetJobResult(run_.id, json{{"baseline", EvaluationToJson(b)}}.dump());
    if (run_.observer) run_.observer->OnBaseline(b);
  }

  void OnStage(const std::string& stage, const std::string& algorithm, long end) override {
    if (run_.observer) run_.observer->OnStage(stage, algorithm, end);
  }

  void OnEvaluation(const EvaluationRecord& e, const TuningProgress& p) override {
    if (db_) db_->AppendEvaluation(run_.id, EvaluationRow(e));
    if (run_.observer) run_.observer->OnEvaluation(e, p);
  }

  /// keep_runs "best": the best point's runs, one per scenario, stored and
  /// tagged with the job so the dashboard can open them.
  void OnBestRuns(const EvaluationRecord& best) override {
    if (!db_) return;
    ControllerConfig config;
    const TuningSpec& spec = run_.tuning.spec;
    config.name = spec.controller;
    config.params = best.params;
    for (const auto& [name, value] : spec.fixed) config.params[name] = value;
    for (size_t i = 0; i < best.scenarios.size() && i < spec.scenarios.size(); ++i) {
      SimResult result;
      result.record = best.scenarios[i].record;
      result.metrics = best.scenarios[i].metrics;
      best_runs_.push_back(StoreSimulation(*db_, spec.scenarios[i], config, result,
                                           {"tuning", "tuning-job-" + std::to_string(run_.id)}, "tuning best"));
    }
  }

  const std::vector<int64_t>& best_runs() const { return best_runs_; }

 private:
  db::Database* db_;
  const TuningJobRun& run_;
  std::vector<int64_t> best_runs_;
};

bool IsSet(const std::atomic<bool>* flag) { return flag != nullptr && flag->load(); }
bool IsSet(const std::function<bool()>& f) { return f && f(); }

/// The server's observer: every report becomes an event of the job's log
/// (what GET /api/tunings/{id}/events streams) and the final status its state.
class EventObserver final : public TuningJobObserver {
 public:
  explicit EventObserver(Job& job) : job_(job) {}

  void OnBaseline(const EvaluationRecord& b) override {
    job_.events().Append("baseline", json{{"objective", b.objective}, {"params", b.params}}.dump());
  }
  void OnStage(const std::string& stage, const std::string& algorithm, long end) override {
    job_.events().Append("stage", json{{"stage", stage}, {"algorithm", algorithm}, {"budget_end", end}}.dump());
  }
  void OnEvaluation(const EvaluationRecord& e, const TuningProgress& p) override {
    json event = EvaluationToJson(e);
    event["progress"] = ProgressToJson(p);
    job_.events().Append("evaluation", event.dump());
  }
  void OnStatus(db::JobStatus status, const std::string& error) override {
    job_.SetState(status, error);
  }

 private:
  Job& job_;
};

void Submit(TuningJobs jobs, int64_t id, ResolvedTuning tuning, bool resume) {
  auto job = jobs.pool.Submit(id, "tuning", [jobs, id, tuning = std::move(tuning), resume](Job& j) {
    EventObserver observer(j);
    TuningJobRun run{id, tuning, resume, &j.stop_flag(), [&j] { return j.cancel_requested(); }, &observer};
    RunTuningJob(&jobs.db.Get(), run);  // this worker thread's connection
  });
  if (!job) {
    throw JobError(JobError::Kind::kUnavailable, "the tuning queue is full or the server is stopping; retry later");
  }
}

}  // namespace

int64_t CreateTuningJob(db::Database& database, const TuningSpec& spec, const std::string& label) {
  db::NewJob row;
  row.label = label;
  row.spec_json = TuningSpecToJson(spec).dump();
  row.status = db::JobStatus::kQueued;
  return database.CreateJob(row);
}

db::JobRow ClaimTuningJobForResume(db::Database& database, int64_t job_id) {
  auto job = database.GetJob(job_id);
  if (!job) throw JobError(JobError::Kind::kNotFound, "no tuning job " + std::to_string(job_id));
  const db::JobStatus from[] = {db::JobStatus::kInterrupted};
  if (!database.SetJobStatus(job_id, db::JobStatus::kQueued, from)) {
    throw JobError(JobError::Kind::kConflict,
                   "only an interrupted job can be resumed; job " + std::to_string(job_id) + " is " +
                       std::string(db::ToString(database.GetJob(job_id).value_or(*job).status)),
                   "status");
  }
  job->status = db::JobStatus::kQueued;
  return *job;
}

TuningJobOutcome RunTuningJob(db::Database* database, const TuningJobRun& run) {
  TuningJobOutcome out;
  const auto finish = [&](db::JobStatus status, const std::string& error = "") {
    out.status = status;
    out.error = error;
    if (database) database->SetJobStatus(run.id, status, {}, error);
    if (run.observer) run.observer->OnStatus(status, error);
    return out;
  };
  const auto stopped = [&] { return IsSet(run.cancelled) ? db::JobStatus::kCancelled : db::JobStatus::kInterrupted; };
  if (IsSet(run.stop)) return finish(stopped());  // stopped before its turn came

  TuneControl control;
  if (run.resume && database) {
    LoadPriorEvaluations(*database, *database->GetJob(run.id), control);
    if (run.observer) run.observer->OnReplay(control.prior.size());
  }
  StoringSink sink(database, run);
  control.sink = &sink;
  control.cancel = run.stop;
  control.evaluator = run.evaluator;
  if (database) database->SetJobStatus(run.id, db::JobStatus::kRunning);  // records this process as the owner

  try {
    out.result = RunTuning(run.tuning, control);
  } catch (const EvaluatorLost& e) {
    return finish(db::JobStatus::kInterrupted, e.what());  // nothing wrong with the job: resumable
  } catch (const std::exception& e) {
    return finish(db::JobStatus::kFailed, e.what());
  }
  out.result_json = TuningResultToJson(out.result, database ? json(run.id) : json());
  out.result_json["baseline"] = EvaluationToJson(out.result.baseline);
  out.result_json["stop_reason"] = out.result.stop_reason;
  out.result_json["best_runs"] = sink.best_runs();
  if (database) database->SetJobResult(run.id, out.result_json.dump());
  if (out.result.status == TuningStatus::kDone) return finish(db::JobStatus::kDone);
  return finish(stopped());
}

int64_t SubmitTuningJob(TuningJobs jobs, const ResolvedTuning& tuning, const std::string& label) {
  db::Database& database = jobs.db.Get();
  const int64_t id = CreateTuningJob(database, tuning.spec, label);
  try {
    Submit(jobs, id, tuning, false);
  } catch (const JobError&) {
    database.DeleteJob(id);
    throw;
  }
  return id;
}

void ResumeTuningJob(TuningJobs jobs, int64_t job_id) {
  db::Database& database = jobs.db.Get();
  const db::JobRow job = ClaimTuningJobForResume(database, job_id);
  try {
    Submit(jobs, job_id, ResolvedTuningFromJson(json::parse(job.spec_json)), true);
  } catch (...) {
    database.SetJobStatus(job_id, db::JobStatus::kInterrupted);
    throw;
  }
}

}  // namespace vt
