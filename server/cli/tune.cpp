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

#include "server/cli/commands.h"
#include "server/cli/common.h"
#include "db/database.h"
#include "server/jobs/tuning_job.h"
#include "engine/config_error.h"
#include "server/cli/remote_tuning.h"
#include "server/codec/tuning_json.h"

namespace vt {
namespace {

std::atomic<bool> g_interrupted{false};

extern "C" void OnSignal(int) { g_interrupted.store(true); }

std::vector<OptionSpec> TuneOptions() {
  return {
      {"spec", true, false, "tuning spec JSON file (the /api/tunings body)"},
      {"controller", true, false, "controller to tune (instead of --spec)"},
      {"scenario", true, true, "scenario name or scenario JSON file (instead of --spec)"},
      {"max-evals", true, false, "evaluation budget (default 200, or the spec's)"},
      {"max-seconds", true, false, "time limit in seconds (0: none)"},
      {"algorithm", true, false,
       "GN_DIRECT_L, GN_CRS2_LM, GN_ISRES, GN_ESCH, LN_BOBYQA, LN_NELDERMEAD, LN_SBPLX, LN_COBYLA, auto"},
      {"seed", true, false, "seed of the stochastic algorithms (default 1)"},
      {"threads", true, false, "threads running the scenarios of a candidate (default 1)"},
      {"db", true, false, "store the job and every evaluation in this database"},
      {"label", true, false, "job label in the database (default \"cli\")"},
      {"resume", true, false, "continue the interrupted job with this id (needs --db)"},
      {"json", false, false, "print one JSON object"},
      {"fail-if-worse-than", true, false, "exit 4 when the best objective is above this value"},
      {"server", true, false, "run the job on this vesseltune server (URL) instead of here, and follow it"},
      {"token", true, false, "Bearer token for --server (default $VESSELTUNE_TOKEN)"},
  };
}

/// The spec from --spec or the flags, with the flag overrides applied, checked
/// and resolved (errors name the flag or the field).
ResolvedTuning SpecFromArgs(const Args& args) {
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
    for (const std::string& s : args.GetAll("scenario"))
      j["scenarios"].push_back(ScenarioToJson(ScenarioFromValue(s, "--scenario")));
  }
  const std::vector<std::pair<std::string, std::string>> numeric = {
      {"max-evals", "max_evals"}, {"max-seconds", "max_seconds"}, {"seed", "seed"}, {"threads", "threads"}};
  for (const auto& [flag, key] : numeric) {
    if (args.Has(flag)) j[key] = args.GetNumber(flag, 0.0);
  }
  if (args.Has("algorithm")) j["algorithm"] = args.Get("algorithm");
  try {
    return ResolvedTuningFromJson(j);
  } catch (const ConfigError& e) {
    for (const auto& [flag, key] : numeric) {
      if (e.field() == key && args.Has(flag)) throw ConfigError("--" + flag, e.message());
    }
    if (e.field() == "algorithm" && args.Has("algorithm")) throw ConfigError("--algorithm", e.message());
    throw;
  }
}

/// Progress lines on stderr (the job itself stores what there is to store).
class ProgressLines final : public TuningJobObserver {
 public:
  ProgressLines(int64_t job_id, long budget) : job_id_(job_id), step_(std::max<long>(1, budget / 20)) {}

  void OnBaseline(const EvaluationRecord& b) override {
    std::fprintf(stderr, "tune: baseline (defaults) objective %.6g\n", b.objective);
  }

  void OnStage(const std::string& stage, const std::string& algorithm, long end) override {
    std::fprintf(stderr, "tune: %s stage, %s, up to evaluation %ld\n", stage.c_str(), algorithm.c_str(), end);
  }

  void OnEvaluation(const EvaluationRecord&, const TuningProgress& p) override {
    if (p.done % step_ == 0 || p.done == p.budget) {
      std::fprintf(stderr, "tune: %ld/%ld evaluations, best %.6g (evaluation %ld), %.1f s, eta %.0f s\n", p.done,
                   p.budget, p.best_objective, p.best_index, p.elapsed_seconds, p.eta_seconds);
    }
  }

  void OnReplay(size_t stored) override {
    std::fprintf(stderr, "tune: resuming job %lld with %zu stored evaluations\n", static_cast<long long>(job_id_),
                 stored);
  }

 private:
  int64_t job_id_;
  long step_;
};

}  // namespace

int RunTune(int argc, char** argv) {
  const auto specs = TuneOptions();
  const Args args(argc, argv, 2, specs);
  if (args.Has("help")) {
    std::cout << Usage("tune",
                       "Tunes a controller's parameters over one or more scenarios (docs/tuning.md).\n"
                       "Exit 0 on success, 2 for bad input, 1 on failure, 4 with --fail-if-worse-than\n"
                       "when the best objective is above it, 130 when interrupted (resumable with --db).",
                       specs);
    return 0;
  }
  const bool has_threshold = args.Has("fail-if-worse-than");
  const double threshold = args.GetNumber("fail-if-worse-than", 0.0);

  if (args.Has("server")) {
    for (const char* flag : {"db", "resume"}) {
      if (args.Has(flag)) throw ConfigError(std::string("--") + flag, "not with --server: the server stores the job");
    }
    const RemoteServer server{args.Get("server"), TokenFromArgs(args)};
    const TuningSpec spec = SpecFromArgs(args).spec;  // validated here first: errors name the flag or field
    const RemoteTuningOutcome outcome = RunRemoteTuning(server, TuningSpecToJson(spec), args.Get("label", "cli"));
    return ReportRemoteOutcome(outcome, args.Has("json"),
                               has_threshold ? std::optional<double>(threshold) : std::nullopt);
  }

  std::unique_ptr<db::Database> database;
  if (args.Has("db")) database = std::make_unique<db::Database>(db::ResolveDatabasePath(args.Get("db")));
  TuningJobRun run;
  if (args.Has("resume")) {
    if (!database) throw ConfigError("--resume", "needs --db PATH (the database holding the job)");
    for (const char* flag : {"spec", "controller", "scenario", "max-evals", "max-seconds", "algorithm", "seed"}) {
      if (args.Has(flag)) throw ConfigError(std::string("--") + flag, "a resumed job keeps its stored spec");
    }
    run.id = args.GetInteger("resume", 0);
    run.resume = true;
    database->RecoverInterruptedJobs();  // a killed job still says running; its dead owner makes it interrupted
    db::JobRow job;
    try {
      job = ClaimTuningJobForResume(*database, run.id);
    } catch (const JobError& e) {
      throw ConfigError("--resume", e.what());
    }
    json stored = json::parse(job.spec_json);
    if (args.Has("threads")) stored["threads"] = args.GetNumber("threads", 1.0);  // results do not depend on it
    try {
      run.tuning = ResolvedTuningFromJson(stored);
    } catch (...) {
      database->SetJobStatus(run.id, db::JobStatus::kInterrupted);
      throw;
    }
  } else {
    run.tuning = SpecFromArgs(args);
    if (database) {
      run.id = CreateTuningJob(*database, run.tuning.spec, args.Get("label", "cli"));
      std::fprintf(stderr, "tune: job %lld\n", static_cast<long long>(run.id));
    }
  }

  ProgressLines progress(run.id, run.tuning.spec.max_evals);
  run.observer = &progress;
  run.stop = &g_interrupted;  // Ctrl-C / SIGTERM: interrupted, resumable
  signal(SIGINT, OnSignal);
  signal(SIGTERM, OnSignal);

  const TuningJobOutcome outcome = RunTuningJob(database.get(), run);
  if (outcome.status == db::JobStatus::kFailed) throw std::runtime_error(outcome.error);
  const TuningResult& result = outcome.result;
  const TuningSpec& spec = run.tuning.spec;
  const int64_t job_id = run.id;
  const json out = TuningResultToJson(result, database ? json(job_id) : json());
  if (result.status == TuningStatus::kCancelled) {
    std::fprintf(stderr, "tune: interrupted after %ld evaluations%s\n", result.evaluations,
                 database ? " (resume with --resume and the same --db)" : "");
    return 130;
  }

  if (args.Has("json")) {
    std::cout << out.dump() << "\n";
  } else {
    std::printf("%s: %ld evaluations in %.1f s (%s)\n", spec.controller.c_str(), result.evaluations, result.seconds,
                result.stop_reason.c_str());
    std::printf("  baseline (defaults) objective %.6g\n", result.baseline.objective);
    if (result.best) {
      std::printf("  best objective %.6g at evaluation %ld\n", result.best->objective, result.best->index);
      for (const auto& [k, v] : result.best_params) std::printf("    %s = %.10g\n", k.c_str(), v);
    }
    if (database) std::printf("  job %lld\n", static_cast<long long>(job_id));
  }
  if (has_threshold && (!result.best || result.best->objective > threshold)) {
    std::fprintf(stderr, "tune: best objective %.6g is worse than --fail-if-worse-than %.6g\n",
                 result.best ? result.best->objective : std::nan(""), threshold);
    return 4;
  }
  return 0;
}

}  // namespace vt
