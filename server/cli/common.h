#pragma once
/// What the sub-commands share besides the parser: how the scenario and the
/// controller's parameters are given (simulate, compare, reproduce, tune),
/// the token, the database path, ids and item lists.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "db/database.h"
#include "server/cli/args.h"
#include "engine/controller.h"
#include "engine/scenario.h"
#include "server/codec/json_io.h"
#include "server/codec/scenario_catalog.h"

namespace vt {

/// --scenario NAME|FILE.json, --T, --h.
std::vector<OptionSpec> ScenarioOptions();
/// --param key=value (repeatable), --params FILE.json.
std::vector<OptionSpec> ParamOptions();

/// --scenario (names resolved in `scenarios`) with --T and --h, validated.
Scenario ScenarioFromArgs(const Args& args, const ScenarioCatalog& scenarios);
/// A scenario name (resolved in `scenarios`) or a scenario JSON file (*.json); errors name `field`.
Scenario ScenarioFromValue(const std::string& value, const ScenarioCatalog& scenarios, const std::string& field);
/// Parameters for `controller`: the --params file, then each --param.
/// The file may be {"name": value} or {"controller_name": {...}} keyed by controller
/// (every value an object). A controller a keyed file does not name is an
/// error with `require_entry` (simulate: the one chosen controller), else keeps
/// its defaults (compare and reproduce run several with one file).
ControllerConfig ControllerConfigFromArgs(const Args& args, const std::string& controller, bool require_entry = false);

/// The Bearer token: --token, else $VESSELTUNE_TOKEN, else none ("").
std::string TokenFromArgs(const Args& args);

/// The scenarios a command's names mean: the built-ins, and for a command
/// with --db the stored ones of its database file, opened in `holder` when a
/// name is not a built-in (only if the file exists: a name never creates a
/// database). `holder` must outlive the catalog.
ScenarioCatalog CliScenarios(const Args& args, std::optional<db::Database>& holder);

/// Reads a whole file as JSON; ConfigError(field) when missing or malformed.
json ReadJsonFile(const std::string& path, const std::string& field);

/// The --db option of the commands that read stored results.
OptionSpec DatabaseOption(const std::string& help);
/// The database file: --db, else $VESSELTUNE_DB, else ./data/vesseltune.db.
/// Commands that write (simulate, compare, reproduce, tune, serve) open it
/// with db::Database, which creates a missing file.
std::string DatabasePath(const Args& args);
/// The same for a command that only reads (or deletes) what is stored: a
/// missing file is an error naming the path instead of a new empty database.
std::string ExistingDatabasePath(const Args& args);

/// The one id after the action (runs show ID): a positive integer;
/// ConfigError("ID", `missing`) without exactly one.
int64_t IdArgument(const Args& args, const std::string& missing);

/// An item list as the API writes one: {"items": [...]} plus, for the
/// outputs that had it before, the same list under its old key.
json ItemList(const json& items, const std::string& old_key = "");

}  // namespace vt
