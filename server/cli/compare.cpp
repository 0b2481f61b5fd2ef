// vesseltune compare: several controllers on one scenario, run in parallel
// threads; a table of metrics with each value's ratio to the best, or JSON.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>

#include "server/cli/commands.h"
#include "server/cli/common.h"
#include "server/study/comparison.h"
#include "server/codec/csv_export.h"
#include "engine/config_error.h"
#include "server/store/study_storage.h"
#include "server/store/run_storage.h"

namespace vt {
namespace {

std::vector<OptionSpec> CompareOptions() {
  std::vector<OptionSpec> specs = ScenarioOptions();
  specs.push_back({"controllers", true, false, "comma-separated controller names", "every controller but open_loop"});
  specs.push_back({"params", true, false, "JSON file of parameters keyed by controller: {\"pid\": {...}}",
                   "every controller at its defaults"});
  specs.push_back({"json", false, false, "print one JSON object"});
  specs.push_back({"csv-dir", true, false, "write each run's record to DIR/<controller>.csv"});
  specs.push_back({"db", true, false,
                   "store every run with its series and the comparison in this database (created if missing)"});
  specs.push_back({"float32", false, false, "store the series as float32, lossy and about 4x smaller (with --db)"});
  return specs;
}

std::vector<std::string> ControllerNames(const Args& args) {
  std::vector<std::string> names;
  if (!args.Has("controllers")) {
    for (const ControllerInfo& info : Controllers()) {
      if (info.name != "open_loop") names.push_back(info.name);
    }
    return names;
  }
  std::stringstream list(args.Get("controllers"));
  std::set<std::string> seen;
  for (std::string name; std::getline(list, name, ',');) {
    try {
      FindController(name);
    } catch (const ConfigError& e) {
      throw ConfigError("--controllers", e.message());
    }
    if (!seen.insert(name).second) throw ConfigError("--controllers", "'" + name + "' is listed twice");
    names.push_back(name);
  }
  if (names.empty()) throw ConfigError("--controllers", "names no controller");
  return names;
}

/// Writes each run's full record as DIR/<controller>.csv (the directory is created).
void WriteRunRecords(const std::string& dir, const std::vector<StudyRun>& runs, const std::string& field) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw ConfigError(field, "cannot create '" + dir + "': " + ec.message());
  for (const StudyRun& run : runs) {
    const std::string path = (std::filesystem::path(dir) / (run.config.name + ".csv")).string();
    std::ofstream out(path);
    if (!out) throw ConfigError(field, "cannot write '" + path + "'");
    WriteRecordCsv(out, run.result.record);
  }
}

int Run(const Args& args) {
  std::optional<db::Database> stored_scenarios;
  const Scenario scenario = ScenarioFromArgs(args, CliScenarios(args, stored_scenarios));
  std::vector<StudyJob> jobs;
  for (const std::string& name : ControllerNames(args)) jobs.push_back({scenario, ControllerConfigFromArgs(args, name)});

  SimOptions options;
  options.record = args.Has("csv-dir") || args.Has("db");
  if (args.Has("float32") && !args.Has("db")) throw ConfigError("--float32", "only applies to stored runs: add --db PATH");
  std::optional<db::Database> database;  // opened first so a bad path fails before the runs
  if (args.Has("db")) database.emplace(args.Get("db"), WithRunText());
  const std::vector<StudyRun> runs = RunStudy(jobs, options);
  if (args.Has("csv-dir")) WriteRunRecords(args.Get("csv-dir"), runs, "--csv-dir");
  std::optional<StoredStudy> stored;
  if (database) stored = StoreComparison(*database, runs, "compare", {"compare"},
                                          args.Has("float32") ? db::SeriesEncoding::kZstdFloat32
                                                              : db::SeriesEncoding::kZstdFloat64);

  bool diverged = false;
  for (const StudyRun& r : runs) diverged = diverged || r.result.metrics.diverged;
  if (args.Has("json")) {
    json out = ComparisonToJson(runs);
    if (stored) {
      out["ids"] = stored->run_ids;
      out["comparison_id"] = stored->comparison_id;
    }
    std::cout << out.dump() << "\n";
  } else {
    std::printf("compare on %s: %zu controllers, T = %g s, h = %g s; (ratio to the best of each column)\n",
                scenario.name.c_str(), runs.size(), scenario.T, scenario.h);
    std::cout << ComparisonTable(runs);
    if (stored) PrintStoredStudy(*stored, args.Get("db"));
  }
  return diverged ? 3 : 0;
}

}  // namespace

Command CompareCommand() {
  return {"compare",
          "run several controllers on one scenario, side by side",
          "compare --scenario NAME|FILE [options]",
          "Runs several controllers on one scenario and compares their metrics (exit 3 when one diverged).",
          CompareOptions(),
          {"vesseltune compare --scenario paper-case2 --controllers tlc,adsmc,pid --csv-dir runs/"},
          false,
          Run};
}

}  // namespace vt
