#include "server/jobs/tuning_job.h"

#include <algorithm>
#include <vector>

#include "db/disk_reserve.h"
#include "db/errors.h"
#include "db/series_codec.h"

#include "engine/controller_registry.h"
#include "server/codec/tuning_json.h"
#include "server/store/run_storage.h"
#include "server/store/tuning_store.h"

namespace vt {
namespace {

/// Stores what the tuner reports (when there is a database), on the job's
/// thread, and passes it on to the observer. Each write is built here and
/// handed to the store whole (the writer thread only writes it).
class StoringSink final : public TuningSink {
 public:
  StoringSink(const db::Writer* store, const TuningJobRun& run) : store_(store), run_(run) {}

  void OnBaseline(const EvaluationRecord& b) override {
    if (store_) {
      const std::string result = json{{"baseline", EvaluationToJson(b)}}.dump();
      store_->Write([&](db::Database& d) { d.SetJobResult(run_.id, result); }, result.size());
    }
    if (run_.observer) run_.observer->OnBaseline(b);
  }

  void OnStage(const std::string& stage, const std::string& algorithm, long end) override {
    if (run_.observer) run_.observer->OnStage(stage, algorithm, end);
  }

  void OnEvaluation(const EvaluationRecord& e, const TuningProgress& p) override {
    if (store_) {
      const db::NewEvaluation row = EvaluationRow(e);
      store_->Write([&](db::Database& d) { d.AppendEvaluation(run_.id, row); },
                    row.params_json.size() + row.metrics_json.size());
    }
    if (run_.observer) run_.observer->OnEvaluation(e, p);
  }

  /// keep_runs "best": the best point's runs, one per scenario, stored and
  /// tagged with the job so the dashboard can open them (all in one write).
  void OnBestRuns(const EvaluationRecord& best) override {
    if (!store_) return;
    ControllerConfig config;
    const TuningSpec& spec = run_.tuning.spec;
    config.name = spec.controller;
    config.params = best.params;
    for (const auto& [name, value] : spec.fixed) config.params[name] = value;
    const size_t n = std::min(best.scenarios.size(), spec.scenarios.size());
    std::vector<SimResult> results(n);
    std::vector<db::NewRun> rows;
    std::vector<db::EncodedSeries> encoded(n);
    size_t bytes = 0;
    for (size_t i = 0; i < n; ++i) {
      results[i].record = best.scenarios[i].record;
      results[i].metrics = best.scenarios[i].metrics;
      rows.push_back(MakeNewRun(spec.scenarios[i], config, results[i],
                                {"tuning", "tuning-job-" + std::to_string(run_.id)}, "tuning best"));
      encoded[i] = db::EncodeSeries(rows[i].series, rows[i].series_encoding);
      rows[i].encoded = &encoded[i];
      bytes += encoded[i].bytes();
    }
    std::vector<int64_t> ids;
    store_->Write(
        [&](db::Database& d) {
          ids.clear();  // a batch that failed as a whole runs its jobs again, one by one
          for (const db::NewRun& row : rows) ids.push_back(d.InsertRun(row));
        },
        bytes);
    best_runs_.insert(best_runs_.end(), ids.begin(), ids.end());
  }

  const std::vector<int64_t>& best_runs() const { return best_runs_; }

 private:
  const db::Writer* store_;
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
    const db::Writer store = db::Writer::Queued(jobs.db);
    RunTuningJob(&store, run);
  });
  if (!job) {
    throw JobError(JobError::Kind::kUnavailable, "the tuning queue is full or the server is stopping; retry later");
  }
}

}  // namespace

int64_t CreateTuningJob(const db::Writer& store, const TuningSpec& spec, const std::string& label) {
  db::NewJob row;
  row.label = label;
  row.spec_json = TuningSpecToJson(spec).dump();
  row.status = db::JobStatus::kQueued;
  int64_t id = 0;
  store.Write([&](db::Database& d) { id = d.CreateJob(row); }, row.spec_json.size());
  return id;
}

db::JobRow ClaimTuningJobForResume(const db::Writer& store, int64_t job_id) {
  auto job = store.Read().GetJob(job_id);
  if (!job) throw JobError(JobError::Kind::kNotFound, "no tuning job " + std::to_string(job_id));
  const db::JobStatus from[] = {db::JobStatus::kInterrupted};
  bool claimed = false;
  // Compare-and-set on the writer: the status is read and changed in one transaction.
  store.Write([&](db::Database& d) { claimed = d.SetJobStatus(job_id, db::JobStatus::kQueued, from); });
  if (!claimed) {
    throw JobError(JobError::Kind::kConflict,
                   "only an interrupted job can be resumed; job " + std::to_string(job_id) + " is " +
                       std::string(db::ToString(store.Read().GetJob(job_id).value_or(*job).status)),
                   "status");
  }
  job->status = db::JobStatus::kQueued;
  return *job;
}

TuningJobOutcome RunTuningJob(const db::Writer* store, const TuningJobRun& run) {
  TuningJobOutcome out;
  // `alone`: written in a transaction of its own, not in a batch, so that on a
  // full disk SetJobStatus can free the disk reserve to make room for it.
  const auto set_status = [&](db::JobStatus status, const std::string& error = "", bool alone = false) {
    if (store) store->Write([&](db::Database& d) { d.SetJobStatus(run.id, status, {}, error); }, 0, alone);
  };
  const auto finish = [&](db::JobStatus status, const std::string& error = "", bool alone = false) {
    out.status = status;
    out.error = error;
    set_status(status, error, alone);
    if (run.observer) run.observer->OnStatus(status, error);
    return out;
  };
  const auto stopped = [&] { return IsSet(run.cancelled) ? db::JobStatus::kCancelled : db::JobStatus::kInterrupted; };
  // Nothing is wrong with a job the full disk stopped: what it stored is kept
  // and it is resumable once space is freed.
  const auto disk_full = [&](const db::Error& e) {
    return finish(db::JobStatus::kInterrupted,
                  std::string("the disk is full (SQLITE_FULL: ") + e.what() + "); free space, then resume the job", true);
  };
  if (IsSet(run.stop)) return finish(stopped());  // stopped before its turn came

  TuneControl control;
  if (run.resume && store) {
    db::Database& reader = store->Read();
    LoadPriorEvaluations(reader, *reader.GetJob(run.id), control);
    if (run.observer) run.observer->OnReplay(control.prior.size());
  }
  StoringSink sink(store, run);
  control.sink = &sink;
  control.cancel = run.stop;
  control.evaluator = run.evaluator;
  set_status(db::JobStatus::kRunning);  // records this process as the owner

  try {
    out.result = RunTuning(run.tuning, control);
  } catch (const EvaluatorLost& e) {
    return finish(db::JobStatus::kInterrupted, e.what());  // nothing wrong with the job: resumable
  } catch (const db::Error& e) {
    if (db::IsDiskFull(e.code())) return disk_full(e);
    return finish(db::JobStatus::kFailed, e.what());
  } catch (const std::exception& e) {
    return finish(db::JobStatus::kFailed, e.what());
  }
  out.result_json = TuningResultToJson(out.result, store ? json(run.id) : json());
  out.result_json["baseline"] = EvaluationToJson(out.result.baseline);
  out.result_json["stop_reason"] = out.result.stop_reason;
  out.result_json["best_runs"] = sink.best_runs();
  if (store) {
    const std::string result = out.result_json.dump();
    try {
      store->Write([&](db::Database& d) { d.SetJobResult(run.id, result); }, result.size());
    } catch (const db::Error& e) {
      if (!db::IsDiskFull(e.code())) throw;
      return disk_full(e);
    }
  }
  if (out.result.status == TuningStatus::kDone) return finish(db::JobStatus::kDone);
  return finish(stopped());
}

int64_t SubmitTuningJob(TuningJobs jobs, const ResolvedTuning& tuning, const std::string& label) {
  const db::Writer store = db::Writer::Queued(jobs.db);
  const int64_t id = CreateTuningJob(store, tuning.spec, label);
  try {
    Submit(jobs, id, tuning, false);
  } catch (const JobError&) {
    store.Write([&](db::Database& d) { d.DeleteJob(id); });
    throw;
  }
  return id;
}

void ResumeTuningJob(TuningJobs jobs, int64_t job_id, const ScenarioCatalog& scenarios) {
  const db::Writer store = db::Writer::Queued(jobs.db);
  const db::JobRow job = ClaimTuningJobForResume(store, job_id);
  try {
    Submit(jobs, job_id, ResolvedTuningFromJson(json::parse(job.spec_json), scenarios), true);
  } catch (...) {
    store.Write([&](db::Database& d) { d.SetJobStatus(job_id, db::JobStatus::kInterrupted); });
    throw;
  }
}

}  // namespace vt
