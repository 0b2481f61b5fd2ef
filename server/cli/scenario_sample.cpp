// vesseltune scenarios sample: one drawn sample of a scenario ensemble as
// scenario JSON, the same scenario the tuning job simulated as that sample,
// so a worst sample can be run alone (simulate --scenario FILE).
#include <iostream>

#include "engine/config_error.h"
#include "server/cli/commands.h"
#include "server/cli/common.h"
#include "server/codec/ensemble_json.h"
#include "server/codec/tuning_json.h"

namespace vt {
namespace {

std::vector<OptionSpec> SampleOptions() {
  return {
      {"index", true, false, "the sample, 0-based", "", "yes"},
      {"ensemble", true, false, "with a tuning spec file: which of its ensembles, 0-based", "0"},
      {"held-out", false, false, "draw from the held-out ensemble (same vary, the held-out seed)"},
  };
}

/// The ensemble of the file: an ensemble ({"ensemble": {...}} or the inner
/// object) or a tuning spec (--ensemble K of its ensemble entries).
ScenarioEnsemble EnsembleOfFile(const Args& args, const ScenarioCatalog& scenarios, const json& j) {
  if (j.is_object() && j.contains("scenarios")) {
    json spec = j;
    spec.erase("label");  // a POST /api/tunings body is a spec file too
    const TuningSpec s = TuningSpecFromJson(spec, scenarios);
    const long k = args.GetInteger("ensemble", 0);
    if (k < 0 || k >= static_cast<long>(s.ensembles.size())) {
      throw ConfigError("--ensemble", "the spec has " + std::to_string(s.ensembles.size()) + " ensembles, got " +
                                          std::to_string(k));
    }
    return s.ensembles[static_cast<size_t>(k)];
  }
  if (args.Has("ensemble")) throw ConfigError("--ensemble", "only applies to a tuning spec file");
  return EnsembleFileFromJson(j, scenarios, "ensemble");
}

int Run(const Args& args) {
  if (args.positional().size() != 1) throw ConfigError("ENSEMBLE", "give one ensemble or tuning spec JSON file");
  if (!args.Has("index")) throw ConfigError("--index", "is required (the sample, 0-based)");
  std::optional<db::Database> stored_scenarios;
  ScenarioEnsemble e = EnsembleOfFile(args, CliScenarios(args, stored_scenarios), ReadJsonFile(args.positional()[0], "ENSEMBLE"));
  if (args.Has("held-out")) e = HeldOut(e);
  const long index = args.GetInteger("index", 0);
  if (index < 0 || index >= e.samples) {
    throw ConfigError("--index", "must be in [0, " + std::to_string(e.samples - 1) + "], got " + std::to_string(index));
  }
  std::cout << ScenarioToJson(DrawSample(e, static_cast<int>(index))).dump(2) << "\n";
  return 0;
}

}  // namespace

Command ScenarioSampleCommand() {
  return {"scenarios sample",
          "print one drawn sample of a scenario ensemble as scenario JSON",
          "scenarios sample ENSEMBLE.json --index I [--ensemble K] [--held-out]",
          "Draws sample I of the ensemble (docs/tuning.md) exactly as a tuning job draws it and prints it as\n"
          "scenario JSON, which simulate --scenario FILE runs. ENSEMBLE.json holds {\"ensemble\": {...}}, the\n"
          "ensemble object alone, or a whole tuning spec (then --ensemble K picks its K-th ensemble entry).",
          SampleOptions(),
          {"vesseltune scenarios sample ensemble.json --index 12 > worst.json",
           "vesseltune scenarios sample spec.json --ensemble 0 --index 3 --held-out"},
          false,
          Run};
}

}  // namespace vt
