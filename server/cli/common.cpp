#include "server/cli/common.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "engine/config_error.h"

namespace vt {

std::vector<OptionSpec> ScenarioOptions() {
  return {
      {"scenario", true, false, "scenario name (vesseltune scenarios) or a scenario JSON file"},
      {"T", true, false, "override the horizon (s)"},
      {"h", true, false, "override the step (s)"},
  };
}

std::vector<OptionSpec> ParamOptions() {
  return {
      {"param", true, true, "controller parameter key=value"},
      {"params", true, false, "JSON file of controller parameters"},
  };
}

std::string TokenFromArgs(const Args& args) {
  if (args.Has("token")) return args.Get("token");
  const char* env = std::getenv("VESSELTUNE_TOKEN");
  return env != nullptr ? env : "";
}

json ReadJsonFile(const std::string& path, const std::string& field) {
  std::ifstream in(path);
  if (!in) throw ConfigError(field, "cannot read file '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return json::parse(ss.str());
  } catch (const json::parse_error& e) {
    throw ConfigError(field, "'" + path + "' is not valid JSON: " + e.what());
  }
}

Scenario ScenarioFromValue(const std::string& value, const std::string& field) {
  if (value.size() > 5 && value.substr(value.size() - 5) == ".json") {
    return ScenarioFromJson(ReadJsonFile(value, field), "scenario");
  }
  try {
    return FindScenario(value);
  } catch (const ConfigError& e) {
    throw ConfigError(field, e.message());
  }
}

Scenario ScenarioFromArgs(const Args& args) {
  if (!args.Has("scenario")) throw ConfigError("--scenario", "is required (see vesseltune scenarios)");
  Scenario s = ScenarioFromValue(args.Get("scenario"), "--scenario");
  if (args.Has("T")) s.T = args.GetNumber("T", s.T);
  if (args.Has("h")) {
    s.h = args.GetNumber("h", s.h);
    if (s.h <= 0.0) throw ConfigError("--h", "must be > 0, got " + args.Get("h"));
  }
  try {
    ValidateScenario(s);
  } catch (const ConfigError& e) {
    if (e.field() == "T" || e.field() == "h") throw ConfigError("--" + e.field(), e.message());
    throw;
  }
  return s;
}

ControllerConfig ControllerConfigFromArgs(const Args& args, const std::string& controller) {
  ControllerConfig config;
  config.name = controller;
  if (args.Has("params")) {
    json j = ReadJsonFile(args.Get("params"), "--params");
    // Keyed by controller when every value is an object: a controller the
    // file does not name keeps its defaults (compare/reproduce run several).
    const bool keyed = j.is_object() && !j.empty() &&
                       std::all_of(j.begin(), j.end(), [](const json& v) { return v.is_object(); });
    if (keyed) j = j.contains(controller) ? j[controller] : json::object();
    if (j.is_object() && j.contains("tau_table")) {
      config.tau_table = TauTableFromJson(j["tau_table"], "tau_table");
      j.erase("tau_table");
    }
    config.params = ParamsFromJson(j, "params");
  }
  for (const std::string& kv : args.GetAll("param")) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) throw ConfigError("--param", "expected key=value, got '" + kv + "'");
    const std::string key = kv.substr(0, eq);
    config.params[key] = ParseNumber(kv.substr(eq + 1), "params." + key);
  }
  return config;
}

}  // namespace vt
