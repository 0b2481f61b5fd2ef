#pragma once
/// Options shared by the sub-commands that run simulations (simulate, compare,
/// reproduce, tune): how the scenario and the controller's parameters are given.
#include <string>
#include <vector>

#include "server/cli/args.h"
#include "engine/controller.h"
#include "engine/scenario.h"
#include "server/codec/json_io.h"

namespace vt {

/// --scenario NAME|FILE.json, --T, --h.
std::vector<OptionSpec> ScenarioOptions();
/// --param key=value (repeatable), --params FILE.json.
std::vector<OptionSpec> ParamOptions();

Scenario ScenarioFromArgs(const Args& args);
/// A built-in scenario name or a scenario JSON file (*.json); errors name `field`.
Scenario ScenarioFromValue(const std::string& value, const std::string& field);
/// Parameters for `controller`: the --params file, then each --param.
/// The file may be {"name": value} or {"controller_name": {...}} keyed by controller
/// (every value an object); a controller a keyed file does not name keeps its defaults.
ControllerConfig ControllerConfigFromArgs(const Args& args, const std::string& controller);

/// The Bearer token: --token, else $VESSELTUNE_TOKEN, else none ("").
std::string TokenFromArgs(const Args& args);

/// Reads a whole file as JSON; ConfigError(field) when missing or malformed.
json ReadJsonFile(const std::string& path, const std::string& field);

}  // namespace vt
