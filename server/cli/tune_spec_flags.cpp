// The flags of `vesseltune tune` that edit the spec (the objective, fixed
// values, constraints, an ensemble --scenario file) and --save-params.
#include "server/cli/tune_spec_flags.h"

#include <cstdlib>
#include <fstream>

#include "engine/config_error.h"
#include "server/cli/common.h"
#include "tuning/tuning_spec.h"

namespace vt {
namespace {

/// "K=V" of --fixed, V a number.
std::pair<std::string, double> FixedValue(const std::string& kv) {
  const auto eq = kv.find('=');
  if (eq == std::string::npos || eq == 0) throw ConfigError("--fixed", "expected K=V, got '" + kv + "'");
  try {
    return {kv.substr(0, eq), ParseNumber(kv.substr(eq + 1), "--fixed")};
  } catch (const ConfigError& e) {
    throw ConfigError("--fixed", "'" + kv + "': " + e.message());
  }
}

/// "X,Y,PSI" of --weights.
json WeightsValue(const std::string& text) {
  json w = json::array();
  size_t start = 0;
  for (;;) {
    const size_t comma = text.find(',', start);
    w.push_back(ParseNumber(text.substr(start, comma - start), "--weights"));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (w.size() != 3) throw ConfigError("--weights", "expected three weights X,Y,PSI, got '" + text + "'");
  return w;
}

}  // namespace

std::string AlgorithmList() {
  std::string list;
  for (const auto& [algorithm, name] : AlgorithmNames()) list += (list.empty() ? "" : ", ") + name;
  return list;
}

/// The objective flags over the spec's objective (a field the flags set is
/// reported as the flag when it is wrong).
void ApplyObjectiveFlags(const Args& args, json& j) {
  const bool any = args.Has("metric") || args.Has("weights") || args.Has("aggregate") || args.Has("tv-weight");
  if (!any) return;
  if (!j.contains("objective")) j["objective"] = json::object();
  if (!j["objective"].is_object()) return;  // the parser names the spec's field
  json& o = j["objective"];
  if (args.Has("metric")) o["metric"] = args.Get("metric");
  if (args.Has("weights")) o["weights"] = WeightsValue(args.Get("weights"));
  if (args.Has("aggregate")) o["aggregate"] = args.Get("aggregate");
  if (args.Has("tv-weight")) o["tv_weight"] = args.GetNumber("tv-weight", 0.0);
}

/// The flag that set a field of the spec, if a flag did ("" otherwise).
std::string FlagOf(const Args& args, const std::string& field, size_t spec_constraints) {
  const std::pair<const char*, const char*> prefixes[] = {
      {"objective.metric", "metric"},       {"objective.weights", "weights"}, {"objective.aggregate", "aggregate"},
      {"objective.tv_weight", "tv-weight"}, {"max_evals", "max-evals"},       {"max_seconds", "max-seconds"},
      {"seed", "seed"},                     {"threads", "threads"},           {"algorithm", "algorithm"},
      {"label", "label"}};
  for (const auto& [prefix, flag] : prefixes) {
    if (field.rfind(prefix, 0) == 0 && args.Has(flag)) return std::string("--") + flag;
  }
  if (field.rfind("fixed.", 0) == 0 && args.Has("fixed")) {
    for (const std::string& kv : args.GetAll("fixed")) {
      if (FixedValue(kv).first == field.substr(6)) return "--fixed";
    }
  }
  // --scenario FILE: the file's field is the scenario's ("scenario.vessel.m11").
  if (field.rfind("scenarios[", 0) == 0 && !args.Has("spec") && args.GetAll("scenario").size() == 1) {
    const size_t close = field.find(']');
    if (close != std::string::npos) return "scenario" + field.substr(close + 1);
  }
  if (field.rfind("constraints[", 0) == 0 && args.Has("constraint")) {
    const size_t index = std::strtoul(field.c_str() + 12, nullptr, 10);
    if (index >= spec_constraints) return "--constraint";
  }
  return "";
}

/// A --scenario value as a spec entry: a name, a scenario file, or an
/// ensemble file ({"ensemble": {...}}, passed on for the spec's parser).
json ScenarioEntryFromValue(const std::string& value, const ScenarioCatalog& scenarios) {
  const bool file = value.size() > 5 && value.compare(value.size() - 5, 5, ".json") == 0;
  if (file) {
    const json j = ReadJsonFile(value, "--scenario");
    if (j.is_object() && j.contains("ensemble")) return j;
  }
  return ScenarioToJson(ScenarioFromValue(value, scenarios, "--scenario"));
}

/// tune --save-params FILE: the best parameters keyed by the controller, the
/// keyed form simulate --params (and compare, reproduce) read.
void SaveParams(const Args& args, const std::string& controller, const json& best_params) {
  if (!args.Has("save-params")) return;
  if (!best_params.is_object()) throw std::runtime_error("tune: no best parameters to save (no evaluation ran)");
  const std::string path = args.Get("save-params");
  std::ofstream out(path);
  out << json{{controller, best_params}}.dump(2) << "\n";
  if (!out.flush()) throw ConfigError("--save-params", "cannot write '" + path + "'");
}


void ApplySpecFlags(const Args& args, json& j) {
  ApplyObjectiveFlags(args, j);
  if (args.Has("fixed")) {
    if (!j.contains("fixed")) j["fixed"] = json::object();
    for (const std::string& kv : args.GetAll("fixed")) {
      const auto [key, value] = FixedValue(kv);
      if (j["fixed"].is_object()) j["fixed"][key] = value;
    }
  }
  if (args.Has("constraint")) {
    if (!j.contains("constraints")) j["constraints"] = json::array();
    for (const std::string& c : args.GetAll("constraint")) {
      if (j["constraints"].is_array()) j["constraints"].push_back(c);
    }
  }
}

}  // namespace vt
