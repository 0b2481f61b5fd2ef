// vesseltune simulate: one scenario, one controller; metrics to stdout
// (a table, or one JSON object with --json), the full record to --csv, and
// with --db the run stored (its id printed, "id" in the JSON).
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>

#include "server/cli/commands.h"
#include "server/cli/common.h"
#include "server/codec/csv_export.h"
#include "engine/config_error.h"
#include "engine/simulator.h"
#include "server/store/run_storage.h"

namespace vt {
namespace {

std::vector<OptionSpec> SimulateOptions() {
  std::vector<OptionSpec> specs = ScenarioOptions();
  specs.push_back({"controller", true, false, "controller name (vesseltune controllers)", "", "yes"});
  for (const OptionSpec& p : ParamOptions()) specs.push_back(p);
  specs.push_back({"record-every", true, false, "keep every k-th sample in the record of --csv / --db", "1"});
  specs.push_back({"json", false, false, "print one JSON object"});
  specs.push_back({"csv", true, false, "write the recorded series to this CSV file"});
  specs.push_back({"db", true, false, "store the run with its series in this SQLite database (created if missing) and print its id"});
  specs.push_back({"tag", true, true, "tag of the stored run (with --db)", "none"});
  specs.push_back({"label", true, false, "label of the stored run (with --db)", "none"});
  specs.push_back({"float32", false, false, "store the series as float32, lossy and about 4x smaller (with --db)"});
  return specs;
}

void PrintAxisRow(const char* label, const Axis3& a) {
  std::printf("  %-24s %14.6g %14.6g %14.6g\n", label, a[0], a[1], a[2]);
}

int Run(const Args& args) {
  std::optional<db::Database> stored_scenarios;
  const Scenario scenario = ScenarioFromArgs(args, CliScenarios(args, stored_scenarios));
  if (!args.Has("controller")) throw ConfigError("--controller", "is required (see vesseltune controllers)");
  // A keyed --params file (tune --save-params writes one) must name this controller.
  const ControllerConfig config = ControllerConfigFromArgs(args, args.Get("controller"), true);
  auto controller = MakeController(config, scenario);

  SimOptions options;
  const long every = args.GetInteger("record-every", 1);
  if (every < 1 || every > 1'000'000) throw ConfigError("--record-every", "must be in [1, 1000000]");
  options.record_every = static_cast<int>(every);
  // The 10 MB record of a 300 s run is only worth its page faults when it is kept.
  options.record = args.Has("csv") || args.Has("db");
  if ((args.Has("tag") || args.Has("label") || args.Has("float32")) && !args.Has("db")) {
    throw ConfigError(args.Has("tag") ? "--tag" : args.Has("label") ? "--label" : "--float32",
                      "only applies to a stored run: add --db PATH");
  }
  // Opened before the simulation so a bad path fails fast.
  std::optional<db::Database> database;
  if (args.Has("db")) database.emplace(args.Get("db"), WithRunText());
  const SimResult result = Simulate(scenario, *controller, options);
  std::optional<int64_t> id;
  if (database) {
    id = StoreSimulation(*database, scenario, config, result, args.GetAll("tag"), args.Get("label"),
                         args.Has("float32") ? db::SeriesEncoding::kZstdFloat32 : db::SeriesEncoding::kZstdFloat64);
  }

  if (args.Has("csv")) {
    std::ofstream out(args.Get("csv"));
    if (!out) throw ConfigError("--csv", "cannot write '" + args.Get("csv") + "'");
    WriteRecordCsv(out, result.record);
  }
  if (args.Has("json")) {
    json summary = SimulationSummaryToJson(scenario, config, result);
    if (id) summary["id"] = *id;
    if (!options.record) summary.erase("samples");  // no record was kept (see --csv, --db)
    std::cout << summary.dump() << "\n";
  } else {
    const Metrics& m = result.metrics;
    std::printf("%s on %s: %ld steps, %.2f ms%s\n", config.name.c_str(), scenario.name.c_str(), m.steps, m.wall_ms,
                m.diverged ? " (DIVERGED)" : "");
    std::printf("  %-24s %14s %14s %14s\n", "metric", "x / surge", "y / sway", "psi / yaw");
    PrintAxisRow("ITAE", m.itae);
    PrintAxisRow("ITAE vs eta_d*", m.itae_vs_filtered);
    PrintAxisRow("IAE", m.iae);
    PrintAxisRow("ISE", m.ise);
    PrintAxisRow("max |e| after settle", m.max_error_after_settle);
    PrintAxisRow("int |tau| dt", m.control_energy);
    PrintAxisRow("total variation tau", m.total_variation);
    PrintAxisRow("saturated fraction", m.saturated_fraction);
    if (id) std::printf("stored run %lld in %s\n", static_cast<long long>(*id), database->path().c_str());
  }
  return result.metrics.diverged ? 3 : 0;
}

}  // namespace

Command SimulateCommand() {
  return {"simulate",
          "run one scenario with one controller",
          "simulate --scenario NAME|FILE --controller NAME [options]",
          "Runs one scenario with one controller and prints its metrics (exit 3 when it diverged).",
          SimulateOptions(),
          {"vesseltune simulate --scenario paper-case2 --controller pid --json",
           "vesseltune simulate --scenario calm --controller open_loop --param tau_u=1 --T 600 --csv run.csv"},
          false,
          Run};
}

}  // namespace vt
