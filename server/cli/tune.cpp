// vesseltune tune: one tuning job from a spec file or flags; progress to
// stderr, the result to stdout (a summary, or one JSON object with --json).
// With --db every evaluation is stored as it completes, and a job whose
// process died (or was interrupted with Ctrl-C / SIGTERM) continues with
// `vesseltune tune --resume ID --db PATH`.
#include <signal.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>

#include "server/cli/commands.h"
#include "server/cli/common.h"
#include "db/database.h"
#include "server/jobs/tuning_job.h"
#include "engine/config_error.h"
#include "server/cli/remote_tuning.h"
#include "server/codec/tuning_json.h"
#include "server/codec/tuning_request.h"
#include "server/cli/tune_progress.h"
#include "server/cli/tune_spec_flags.h"
#include "server/mpi/mpi_job.h"
#include "server/store/run_storage.h"

namespace vt {
namespace {

std::atomic<bool> g_interrupted{false};

extern "C" void OnSignal(int) { g_interrupted.store(true); }

std::vector<OptionSpec> TuneOptions() {
  return {
      {"spec", true, false, "tuning spec JSON file: any body POST /api/tunings takes (label included)", "",
       "unless --controller and --scenario"},
      {"controller", true, false, "controller to tune (instead of --spec)", "", "without --spec"},
      {"scenario", true, true, "scenario name, scenario JSON file or ensemble JSON file (instead of --spec)", "",
       "without --spec"},
      {"max-evals", true, false, "evaluation budget", "the spec's, else 200"},
      {"max-seconds", true, false, "time limit in seconds (0: none)", "the spec's, else 0"},
      {"algorithm", true, false, AlgorithmList(), "the spec's, else auto"},
      {"seed", true, false, "seed of the stochastic algorithms", "the spec's, else 1"},
      {"threads", true, false, "threads running the scenarios of a candidate", "the spec's, else 1"},
      {"metric", true, false, "objective.metric: itae, itae_vs_filtered, iae, ise, max_error_after_settle",
       "the spec's, else itae"},
      {"weights", true, false, "objective.weights: three axis weights X,Y,PSI", "the spec's, else 1,1,1"},
      {"aggregate", true, false, "objective.aggregate over the scenarios: sum or max", "the spec's, else sum"},
      {"tv-weight", true, false, "objective.tv_weight: weight of the total variation of tau (chattering)",
       "the spec's, else 0"},
      {"fixed", true, true, "hold parameter K at V, never searched (K=V; added to the spec's fixed)"},
      {"constraint", true, true, "a constraint such as omega_21/omega_11>=3 (added to the spec's constraints)"},
      {"save-params", true, false,
       "write the best parameters to this file, keyed by controller ({\"tlc\": {...}}), as simulate --params reads"},
      {"db", true, false, "store the job and every evaluation in this database (created if missing)"},
      {"label", true, false, "job label in the database or on the server", "the spec's label, else \"cli\""},
      {"resume", true, false, "continue the interrupted job with this id (needs --db)"},
      {"json", false, false, "print one JSON object (the same keys locally and with --server)"},
      {"fail-if-worse-than", true, false, "exit 4 when the best objective is above this value"},
      {"server", true, false, "run the job on this vesseltune server (URL) instead of here, and follow it"},
      {"token", true, false, "Bearer token for --server", "$VESSELTUNE_TOKEN"},
      {"mpi", false, false, "under mpirun: rank 0 searches and stores, the other ranks simulate (docs/scale.md)"},
  };
}

/// The request (label and spec) from --spec or the flags, with the flag
/// overrides applied, parsed as POST /api/tunings parses its body.
TuningRequest RequestFromArgs(const Args& args, const ScenarioCatalog& scenarios) {
  json j;
  if (args.Has("spec")) {
    for (const char* flag : {"controller", "scenario"}) {
      if (args.Has(flag)) throw ConfigError(std::string("--") + flag, "give it in the spec file, not beside --spec");
    }
    j = ReadJsonFile(args.Get("spec"), "--spec");
    if (!j.is_object()) throw ConfigError("--spec", "must hold a JSON object");
  } else {
    if (!args.Has("controller")) throw ConfigError("--controller", "is required (or --spec FILE.json)");
    if (!args.Has("scenario")) throw ConfigError("--scenario", "is required at least once (or --spec FILE.json)");
    j["controller"] = args.Get("controller");
    j["scenarios"] = json::array();
    for (const std::string& s : args.GetAll("scenario")) j["scenarios"].push_back(ScenarioEntryFromValue(s, scenarios));
  }
  const std::vector<std::pair<std::string, std::string>> numeric = {
      {"max-evals", "max_evals"}, {"max-seconds", "max_seconds"}, {"seed", "seed"}, {"threads", "threads"}};
  for (const auto& [flag, key] : numeric) {
    if (args.Has(flag)) j[key] = args.GetNumber(flag, 0.0);
  }
  if (args.Has("algorithm")) j["algorithm"] = args.Get("algorithm");
  if (args.Has("label")) j["label"] = args.Get("label");
  if (!j.contains("label") || j["label"].is_null()) j["label"] = "cli";
  const size_t spec_constraints = j.contains("constraints") && j["constraints"].is_array() ? j["constraints"].size() : 0;
  ApplySpecFlags(args, j);
  try {
    return TuningRequestFromJson(j, scenarios);
  } catch (const ConfigError& e) {
    const std::string flag = FlagOf(args, e.field(), spec_constraints);
    if (flag == "--fixed") throw ConfigError(flag, e.field().substr(6) + ": " + e.message());
    if (!flag.empty()) throw ConfigError(flag, e.message());
    throw;
  }
}

/// The job's reports on stderr (the job itself stores what there is to store).
class ProgressObserver final : public TuningJobObserver {
 public:
  ProgressObserver(int64_t job_id, TuneProgress& progress) : job_id_(job_id), progress_(progress) {}

  void OnBaseline(const EvaluationRecord& b) override { progress_.Baseline(b.objective); }

  void OnStage(const std::string& stage, const std::string& algorithm, long end) override {
    progress_.Stage(stage, algorithm, end);
  }

  void OnEvaluation(const EvaluationRecord&, const TuningProgress& p) override {
    progress_.Evaluation({p.done, p.budget, p.best_objective, p.best_index, p.elapsed_seconds, p.eta_seconds, p.stage});
  }

  void OnReplay(size_t stored) override {
    progress_.Message("tune: resuming job " + std::to_string(job_id_) + " with " + std::to_string(stored) +
                      " stored evaluations");
  }

 private:
  int64_t job_id_;
  TuneProgress& progress_;
};

std::optional<double> Threshold(const Args& args) {
  if (!args.Has("fail-if-worse-than")) return std::nullopt;
  return args.GetNumber("fail-if-worse-than", 0.0);
}

/// tune --server: the job runs there; this process follows it.
int RunOnServer(const Args& args, const ScenarioCatalog& scenarios, TuneProgress& progress) {
  for (const char* flag : {"db", "resume"}) {
    if (args.Has(flag)) throw ConfigError(std::string("--") + flag, "not with --server: the server stores the job");
  }
  const RemoteServer server{args.Get("server"), TokenFromArgs(args)};
  const TuningRequest request = RequestFromArgs(args, scenarios);  // validated here first: errors name the flag or field
  const RemoteTuningOutcome outcome = RunRemoteTuning(server, TuningSpecToJson(request.tuning.spec), request.label, progress);
  const int status = ReportRemoteOutcome(outcome, args.Has("json"), Threshold(args));
  if (outcome.status == "done") {
    const json& best = outcome.result.value("best", json());
    SaveParams(args, request.tuning.spec.controller, best.is_object() ? best.value("params", json()) : json());
  }
  return status;
}

/// tune --resume ID --db PATH: the interrupted job claimed again, with its stored spec.
void PrepareResume(const Args& args, const ScenarioCatalog& scenarios, std::unique_ptr<db::Database>& database,
                   TuningJobRun& run) {
  if (!args.Has("db")) throw ConfigError("--resume", "needs --db PATH (the database holding the job)");
  for (const char* flag : {"spec", "controller", "scenario", "max-evals", "max-seconds", "algorithm", "seed", "metric",
                           "weights", "aggregate", "tv-weight", "fixed", "constraint"}) {
    if (args.Has(flag)) throw ConfigError(std::string("--") + flag, "a resumed job keeps its stored spec");
  }
  database = std::make_unique<db::Database>(ExistingDatabasePath(args), WithRunText());
  run.id = args.GetInteger("resume", 0);
  run.resume = true;
  database->RecoverInterruptedJobs();  // a killed job still says running; its dead owner makes it interrupted
  db::JobRow job;
  try {
    job = ClaimTuningJobForResume(db::Writer::Direct(*database), run.id);
  } catch (const JobError& e) {
    throw ConfigError("--resume", e.what());
  }
  json stored = json::parse(job.spec_json);
  if (args.Has("threads")) stored["threads"] = args.GetNumber("threads", 1.0);  // results do not depend on it
  try {
    run.tuning = ResolvedTuningFromJson(stored, scenarios);
  } catch (...) {
    database->SetJobStatus(run.id, db::JobStatus::kInterrupted);
    throw;
  }
}

/// A new job from --spec or the flags; with --db its row is created first.
void PrepareNew(const Args& args, const ScenarioCatalog& scenarios, std::unique_ptr<db::Database>& database,
                TuningJobRun& run, TuneProgress& progress) {
  const TuningRequest request = RequestFromArgs(args, scenarios);
  run.tuning = request.tuning;
  if (!args.Has("db")) return;
  database = std::make_unique<db::Database>(DatabasePath(args), WithRunText());
  run.id = CreateTuningJob(db::Writer::Direct(*database), run.tuning.spec, request.label);
  progress.Message("tune: job " + std::to_string(run.id));
}

void PrintSummary(const TuningSpec& spec, const TuningResult& result, std::optional<int64_t> job_id) {
  std::printf("%s: %ld evaluations in %.1f s (%s)\n", spec.controller.c_str(), result.evaluations, result.seconds,
              result.stop_reason.c_str());
  std::printf("  baseline (defaults) objective %.6g\n", result.baseline.objective);
  if (result.best) {
    std::printf("  best objective %.6g at evaluation %ld\n", result.best->objective, result.best->index);
    for (const auto& [k, v] : result.best_params) std::printf("    %s = %.10g\n", k.c_str(), v);
  }
  for (size_t k = 0; k < result.ensembles.size(); ++k) {
    const EnsembleReport& e = result.ensembles[k];
    std::printf("  ensemble %zu (%s, %d samples, seed %llu): worst cost %.6g (sample %d), defaults %.6g (sample %d)\n", k,
                e.base.c_str(), e.samples, static_cast<unsigned long long>(e.seed), e.best.cost.max,
                e.best.worst_index, e.baseline.cost.max, e.baseline.worst_index);
    if (e.has_held_out) {
      std::printf("    held out (seed %llu): worst cost %.6g, defaults %.6g\n",
                  static_cast<unsigned long long>(e.held_out_seed), e.held_out_best.cost.max,
                  e.held_out_baseline.cost.max);
    }
  }
  if (!result.pareto.empty()) std::printf("  Pareto front: %zu points (--json lists them)\n", result.pareto.size());
  if (job_id) std::printf("  job %lld\n", static_cast<long long>(*job_id));
}

int Run(const Args& args) {
  std::optional<MpiJob> mpi;
  if (args.Has("mpi")) {
    if (args.Has("server")) throw ConfigError("--mpi", "not with --server: the server runs the job");
    mpi.emplace();
    if (!mpi->coordinator()) return mpi->Serve();  // a worker rank: simulates until rank 0 releases it
  }
  std::optional<db::Database> stored_scenarios;
  const ScenarioCatalog scenarios = CliScenarios(args, stored_scenarios);
  TuneProgress progress(stderr, TuneProgress::UseBar());
  if (args.Has("server")) return RunOnServer(args, scenarios, progress);
  const std::optional<double> threshold = Threshold(args);

  std::unique_ptr<db::Database> database;
  TuningJobRun run;
  if (args.Has("resume")) {
    PrepareResume(args, scenarios, database, run);
  } else {
    PrepareNew(args, scenarios, database, run, progress);
  }
  if (mpi) run.evaluator = &mpi->Coordinate(run.tuning.spec);
  ProgressObserver observer(run.id, progress);
  run.observer = &observer;
  run.stop = &g_interrupted;  // Ctrl-C / SIGTERM: interrupted, resumable
  signal(SIGINT, OnSignal);
  signal(SIGTERM, OnSignal);

  std::optional<db::Writer> store;
  if (database) store = db::Writer::Direct(*database);  // this command owns its connection
  const TuningJobOutcome outcome = RunTuningJob(store ? &*store : nullptr, run);
  const TuningResult& result = outcome.result;
  if (outcome.status == db::JobStatus::kInterrupted && !outcome.error.empty()) {  // the MPI job lost a worker
    progress.Finish("");
    std::fprintf(stderr, "tune: %s; the job stopped%s\n", outcome.error.c_str(),
                 database ? (", its evaluations are stored: resume with --resume " + std::to_string(run.id) +
                             " --db " + DatabasePath(args)).c_str()
                          : "");
    return 1;
  }
  if (outcome.status == db::JobStatus::kFailed || result.status == TuningStatus::kCancelled) {
    progress.Finish("");
    if (outcome.status == db::JobStatus::kFailed) throw std::runtime_error(outcome.error);
    if (mpi) std::fprintf(stderr, "tune: the MPI job was stopped: a rank died or mpirun was interrupted\n");
    std::fprintf(stderr, "tune: interrupted after %ld evaluations%s\n", result.evaluations,
                 database ? " (resume with --resume and the same --db)" : "");
    return 130;
  }
  progress.Finish(result.stop_reason);
  if (result.best) {
    json params = json::object();
    for (const auto& [k, v] : result.best_params) params[k] = v;
    SaveParams(args, run.tuning.spec.controller, params);
  } else {
    SaveParams(args, run.tuning.spec.controller, json());
  }
  if (args.Has("json")) {
    // The job's result as stored and as GET /api/tunings/{id} (and so
    // tune --server --json) returns it.
    std::cout << outcome.result_json.dump() << "\n";
  } else {
    PrintSummary(run.tuning.spec, result, database ? std::optional<int64_t>(run.id) : std::nullopt);
  }
  if (threshold && (!result.best || result.best->objective > *threshold)) {
    std::fprintf(stderr, "tune: best objective %.6g is worse than --fail-if-worse-than %.6g\n",
                 result.best ? result.best->objective : std::nan(""), *threshold);
    return 4;
  }
  return 0;
}

}  // namespace

Command TuneCommand() {
  return {"tune",
          "auto-tune a controller's parameters with NLopt or pagmo2 (nightly jobs)",
          "tune --spec FILE | --controller NAME --scenario NAME... [options]",
          "Tunes a controller's parameters over one or more scenarios (docs/tuning.md). Progress on stderr:\n"
          "a bar on a terminal, lines otherwise; the result on stdout. Exit 0 on success, 2 for bad input,\n"
          "1 on failure, 4 with --fail-if-worse-than when the best objective is above it, 130 when\n"
          "interrupted (resumable with --db).",
          TuneOptions(),
          {"vesseltune tune --controller pid --scenario paper-case1 --max-evals 40 --json",
           "vesseltune tune --spec web/tuning/tlc.json --db data/vesseltune.db",
           "vesseltune tune --spec web/tuning/pid.json --server http://127.0.0.1:8080",
           "vesseltune tune --controller tlc --scenario paper-case2 --metric iae --tv-weight 0.01 --fixed lag_comp=1 "
           "--save-params tlc.json"},
          false,
          Run};
}

}  // namespace vt
