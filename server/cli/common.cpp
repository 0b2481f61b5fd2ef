#include "server/cli/common.h"

#include <algorithm>
#include <filesystem>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "db/database.h"
#include "engine/config_error.h"
#include "server/store/scenario_storage.h"
#include "server/store/run_storage.h"

namespace vt {

std::vector<OptionSpec> ScenarioOptions() {
  return {
      {"scenario", true, false, "scenario name (vesseltune scenarios) or a scenario JSON file", "", "yes"},
      {"T", true, false, "override the horizon (s)", "the scenario's"},
      {"h", true, false, "override the step (s)", "the scenario's"},
  };
}

std::vector<OptionSpec> ParamOptions() {
  return {
      {"param", true, true, "controller parameter key=value, applied after --params", "the controller's defaults"},
      {"params", true, false, "JSON file of controller parameters"},
  };
}

OptionSpec DatabaseOption(const std::string& help) {
  return {"db", true, false, help, std::string("$VESSELTUNE_DB, else ") + db::kDefaultPath};
}

std::string DatabasePath(const Args& args) { return db::ResolveDatabasePath(args.Get("db")); }

std::string ExistingDatabasePath(const Args& args) {
  const std::string path = DatabasePath(args);
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) return path;
  const char* source = args.Has("db") ? "--db" : (std::getenv("VESSELTUNE_DB") && *std::getenv("VESSELTUNE_DB"))
                                                     ? "VESSELTUNE_DB"
                                                     : "--db";
  throw ConfigError(source, "no database at '" + path +
                                "' (this command only reads one; a write such as simulate --db creates it)");
}

int64_t IdArgument(const Args& args, const std::string& missing) {
  if (args.positional().size() != 2) throw ConfigError("ID", missing);
  const std::string& text = args.positional()[1];
  const double v = ParseNumber(text, "ID");
  if (v != static_cast<double>(static_cast<int64_t>(v)) || v < 1) {
    throw ConfigError("ID", "must be a positive integer, got " + text);
  }
  return static_cast<int64_t>(v);
}

json ItemList(const json& items, const std::string& old_key) {
  json out = {{"items", items}};
  if (!old_key.empty()) out[old_key] = items;
  return out;
}

std::string TokenFromArgs(const Args& args) {
  if (args.Declares("token") && args.Has("token")) return args.Get("token");
  const char* env = std::getenv("VESSELTUNE_TOKEN");
  return env != nullptr ? env : "";
}

ScenarioCatalog CliScenarios(const Args& args, std::optional<db::Database>& holder) {
  if (!args.Declares("db")) return ScenarioCatalog();
  const std::string path = DatabasePath(args);
  return ScenarioCatalog([path, &holder](const std::string& name) -> std::optional<Scenario> {
    if (!holder) {
      if (!std::filesystem::exists(path)) return std::nullopt;
      holder.emplace(path, WithRunText());
    }
    return LoadStoredScenario(*holder, name);
  });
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

Scenario ScenarioFromValue(const std::string& value, const ScenarioCatalog& scenarios, const std::string& field) {
  if (value.size() > 5 && value.substr(value.size() - 5) == ".json") {
    return ScenarioFromJson(ReadJsonFile(value, field), scenarios, "scenario");
  }
  return scenarios.Resolve(value, field);
}

Scenario ScenarioFromArgs(const Args& args, const ScenarioCatalog& scenarios) {
  if (!args.Has("scenario")) throw ConfigError("--scenario", "is required (see vesseltune scenarios)");
  Scenario s = ScenarioFromValue(args.Get("scenario"), scenarios, "--scenario");
  if (args.Has("T")) s.T = args.GetNumber("T", s.T);
  if (args.Has("h")) {
    s.h = args.GetNumber("h", s.h);
    if (s.h <= 0.0) throw ConfigError("--h", "must be > 0, got " + args.Get("h"));
  }
  try {
    ValidateScenario(s);
  } catch (const ConfigError& e) {
    // A value the flag set is the flag's fault; any other is the scenario's field.
    if ((e.field() == "T" || e.field() == "h") && args.Declares(e.field()) && args.Has(e.field())) {
      throw ConfigError("--" + e.field(), e.message());
    }
    throw ConfigError("scenario." + e.field(), e.message());
  }
  return s;
}

ControllerConfig ControllerConfigFromArgs(const Args& args, const std::string& controller, bool require_entry) {
  ControllerConfig config;
  config.name = controller;
  if (args.Declares("params") && args.Has("params")) {
    json j = ReadJsonFile(args.Get("params"), "--params");
    // Keyed by controller when every value is an object: a controller the
    // file does not name keeps its defaults (compare/reproduce run several).
    const bool keyed = j.is_object() && !j.empty() &&
                       std::all_of(j.begin(), j.end(), [](const json& v) { return v.is_object(); });
    if (keyed && require_entry && !j.contains(controller)) {
      std::string names;
      for (const auto& [name, v] : j.items()) names += (names.empty() ? "" : ", ") + name;
      throw ConfigError("--params", "the file is keyed by controller (" + names + ") and has no entry for '" +
                                        controller + "'");
    }
    if (keyed) j = j.contains(controller) ? j[controller] : json::object();
    if (j.is_object() && j.contains("tau_table")) {
      config.tau_table = TauTableFromJson(j["tau_table"], "tau_table");
      j.erase("tau_table");
    }
    config.params = ParamsFromJson(j, "params");
  }
  for (const std::string& kv : args.Declares("param") ? args.GetAll("param") : std::vector<std::string>{}) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) throw ConfigError("--param", "expected key=value, got '" + kv + "'");
    const std::string key = kv.substr(0, eq);
    config.params[key] = ParseNumber(kv.substr(eq + 1), "params." + key);
  }
  return config;
}

}  // namespace vt
