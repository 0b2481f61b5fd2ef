// vesseltune reproduce: the paper's study in one command. Eight runs (two
// cases x four controllers) in parallel threads; our ITAE beside the paper's
// Tables 3 and 4 under a measurement convention (--variant), JSON with --json,
// the series of Figs. 4-13 with --out; --ablation runs tlc's stress ablation.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>

#include "server/cli/commands.h"
#include "server/cli/common.h"
#include "engine/config_error.h"
#include "server/store/study_storage.h"
#include "server/study/paper_figures.h"
#include "server/study/reproduction.h"
#include "server/study/stress_ablation.h"
#include "server/store/run_storage.h"

namespace vt {
namespace {

int RunStressAblation(const Args& args) {
  for (const char* other : {"out", "db", "params", "variant", "record-every"}) {
    if (args.Has(other)) throw ConfigError(std::string("--") + other, "does not apply with --ablation");
  }
  SimOptions options;
  options.record = false;
  const std::vector<StudyRun> runs = RunStudy(StressAblationJobs(), options);
  if (args.Has("json")) {
    std::cout << StressAblationToJson(runs).dump() << "\n";
  } else {
    std::cout << StressAblationTable(runs);
  }
  return 0;
}

std::vector<OptionSpec> ReproduceOptions() {
  return {
      {"json", false, false, "print one JSON object instead of the tables"},
      {"out", true, false, "write the time series of Figs. 4-13 as CSV files into this directory"},
      {"record-every", true, false, "with --out: keep every k-th sample", "1"},
      {"params", true, false, "JSON file of parameters keyed by controller, e.g. {\"tlc\": {\"lag_comp\": 1}}",
       "every controller at its defaults"},
      {"db", true, false, "store the eight runs with their series and the comparison in this database (created if missing)"},
      {"variant", true, false,
       "measurement convention (scenario, tlc parameter and ITAE overrides) to compare with the paper; "
       "'list' prints them (with --json: {\"items\": [{name, summary, convention, best_fit}]})",
       "faithful"},
      {"ablation", false, false, "instead: tlc's blocks removed one at a time under stress scenarios"},
  };
}

/// --variant list: the measurement conventions, as text or {"items": [...]}.
int ListVariants(const Args& args) {
  if (!args.Has("json")) {
    std::cout << PaperVariantList();
    return 0;
  }
  json items = json::array();
  for (const PaperVariant& v : PaperVariants()) {
    items.push_back({{"name", v.name},
                     {"summary", v.summary},
                     {"convention", v.Convention()},
                     {"best_fit", v.name == BestFittingVariant()}});
  }
  std::cout << ItemList(items).dump() << "\n";
  return 0;
}

int Run(const Args& args) {
  if (args.Get("variant") == "list") return ListVariants(args);
  if (args.Has("ablation")) return RunStressAblation(args);
  const PaperVariant& variant = FindPaperVariant(args.Has("variant") ? args.Get("variant") : "faithful");
  SimOptions options;
  options.record = args.Has("out") || args.Has("db");
  const long every = args.GetInteger("record-every", 1);
  if (every < 1 || every > 1'000'000) throw ConfigError("--record-every", "must be in [1, 1000000]");
  options.record_every = static_cast<int>(every);

  std::vector<StudyJob> jobs = ReproductionJobs();
  std::string overrides;
  for (StudyJob& job : jobs) {
    job.config = ControllerConfigFromArgs(args, job.config.name);
    variant.overrides.Apply(job);
    if (job.scenario.name != jobs.front().scenario.name) continue;
    for (const auto& [key, value] : job.config.params) {
      overrides += (overrides.empty() ? "" : ", ") + job.config.name + "." + key + " = " + FormatNumber(value);
    }
  }

  std::optional<db::Database> database;  // opened first so a bad path fails before the runs
  if (args.Has("db")) database.emplace(args.Get("db"), WithRunText());
  const auto start = std::chrono::steady_clock::now();
  const std::vector<StudyRun> runs = RunStudy(jobs, options);
  const double wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::vector<std::string> written;
  if (args.Has("out")) written = WritePaperFigures(args.Get("out"), runs, "--out");
  std::optional<StoredStudy> stored;
  if (database) stored = StoreStudy(*database, runs, "reproduce");

  bool diverged = false;
  for (const StudyRun& r : runs) diverged = diverged || r.result.metrics.diverged;
  if (args.Has("json")) {
    json out = ReproductionToJson(runs, variant);
    out["wall_ms"] = wall_ms;
    out["files"] = written;
    if (stored) {
      out["ids"] = stored->run_ids;
      out["comparison_id"] = stored->comparison_id;
    }
    std::cout << out.dump() << "\n";
  } else {
    std::printf("configuration: %s\n\n", overrides.empty() ? "every controller at its defaults" : overrides.c_str());
    std::cout << ReproductionTable(runs, variant);
    std::printf("%zu runs in %.1f ms%s\n", runs.size(), wall_ms, diverged ? " (some DIVERGED)" : "");
    for (const std::string& f : written) std::printf("wrote %s\n", f.c_str());
    if (stored) PrintStoredStudy(*stored, args.Get("db"));
  }
  return diverged ? 3 : 0;
}

}  // namespace

Command ReproduceCommand() {
  return {"reproduce",
          "the paper's study: Tables 3 and 4 beside ours, Figs. 4-13 as CSV",
          "reproduce [options]",
          "Runs paper-case1 and paper-case2 with tlc, backstepping, adsmc and pid and prints our ITAE beside the\n"
          "paper's Tables 3 and 4 (under --variant's convention), or with --ablation tlc's blocks removed under stress.",
          ReproduceOptions(),
          {"vesseltune reproduce --out figures/", "vesseltune reproduce --variant list",
           "vesseltune reproduce --ablation --json"},
          false,
          Run};
}

}  // namespace vt
