#pragma once
/// User scenarios in the database: names, validation and the lookup that lets
/// every scenario name (runs, compare, tuning and nightly specs, the CLI)
/// resolve to a stored scenario after the built-ins (a ScenarioCatalog over it,
/// server/codec/scenario_catalog.h).
/// A stored scenario is kept as the complete JSON of ScenarioToJson, so what
/// it means never depends on the scenario it was based on.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "db/database.h"
#include "db/scenario_rows.h"
#include "server/codec/json_io.h"
#include "server/codec/scenario_catalog.h"

namespace vt {

/// 1 to 64 characters of [A-Za-z0-9._-], starting with a letter or digit,
/// and not a built-in's name; ConfigError(field) otherwise.
void ValidateStoredScenarioName(const std::string& name, const std::string& field);

/// Resolves stored names on the database `db()` returns (the catalog calls it
/// only when a name is not a built-in, so requests without one never open the
/// database).
ScenarioLookup StoredScenarioLookup(std::function<db::Database&()> db);

/// A stored scenario by name (nullopt when there is none).
std::optional<Scenario> LoadStoredScenario(db::Database& database, const std::string& name);

/// The scenario of a POST/PUT body: parsed (a "base" may be built-in or
/// stored), validated, named `path_name` when given (the body's name must
/// then be absent or equal), else by the body's own name, which must be a
/// valid stored name; a "base" resolves in `catalog`. Errors are ConfigError under "scenario".
Scenario StoredScenarioFromBody(const json& body, const ScenarioCatalog& catalog, const std::string& path_name = "");

/// The API's item: the scenario's JSON with "builtin" and, for stored ones,
/// "created_at"/"updated_at" (ISO 8601).
json ScenarioItemJson(const Scenario& s, bool builtin, const db::ScenarioRow* row = nullptr);

/// Every built-in, then every stored scenario (by name), as items.
json ListScenarioItems(db::Database& database);

}  // namespace vt
