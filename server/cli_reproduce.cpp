// vesseltune reproduce: the paper's study in one command. Eight runs (two
// cases x four controllers) in parallel threads; our ITAE beside the paper's
// Tables 3 and 4, JSON with --json, the series of Figs. 4-13 with --out.
#include <chrono>
#include <cstdio>
#include <iostream>

#include "cli.h"
#include "cli_common.h"
#include "engine/config_error.h"
#include "paper_figures.h"
#include "reproduction.h"

namespace vt {

int RunReproduce(int argc, char** argv) {
  const std::vector<OptionSpec> specs = {
      {"json", false, false, "print one JSON object instead of the tables"},
      {"out", true, false, "write the time series of Figs. 4-13 as CSV files into this directory"},
      {"record-every", true, false, "with --out: keep every k-th sample (default 1)"},
      {"params", true, false,
       "JSON file of parameters keyed by controller, e.g. {\"tlc\": {\"lag_comp\": 1}} (default: all defaults)"},
  };
  const Args args(argc, argv, 2, specs);
  if (args.Has("help")) {
    std::cout << Usage("reproduce",
                       "Runs paper-case1 and paper-case2 with tlc, backstepping, adsmc and pid and prints our "
                       "ITAE beside the paper's Tables 3 and 4.",
                       specs);
    return 0;
  }
  SimOptions options;
  options.record = args.Has("out");
  const long every = args.GetInteger("record-every", 1);
  if (every < 1 || every > 1'000'000) throw ConfigError("--record-every", "must be in [1, 1000000]");
  options.record_every = static_cast<int>(every);

  std::vector<StudyJob> jobs = ReproductionJobs();
  std::string overrides;
  for (StudyJob& job : jobs) {
    job.config = ControllerConfigFromArgs(args, job.config.name);
    if (job.scenario.name != jobs.front().scenario.name) continue;
    for (const auto& [key, value] : job.config.params) {
      overrides += (overrides.empty() ? "" : ", ") + job.config.name + "." + key + " = " + FormatNumber(value);
    }
  }

  const auto start = std::chrono::steady_clock::now();
  const std::vector<StudyRun> runs = RunStudy(jobs, options);
  const double wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::vector<std::string> written;
  if (args.Has("out")) written = WritePaperFigures(args.Get("out"), runs, "--out");

  bool diverged = false;
  for (const StudyRun& r : runs) diverged = diverged || r.result.metrics.diverged;
  if (args.Has("json")) {
    json out = ReproductionToJson(runs);
    out["wall_ms"] = wall_ms;
    out["files"] = written;
    std::cout << out.dump() << "\n";
  } else {
    std::printf("configuration: %s\n\n", overrides.empty() ? "every controller at its defaults" : overrides.c_str());
    std::cout << ReproductionTable(runs);
    std::printf("%zu runs in %.1f ms%s\n", runs.size(), wall_ms, diverged ? " (some DIVERGED)" : "");
    for (const std::string& f : written) std::printf("wrote %s\n", f.c_str());
  }
  return diverged ? 3 : 0;
}

}  // namespace vt
