#include "server/store/scenario_storage.h"

#include "db/query.h"
#include "engine/config_error.h"

namespace vt {
namespace {

constexpr size_t kMaxStoredName = 64;

bool NameChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
         c == '-';
}

}  // namespace

void ValidateStoredScenarioName(const std::string& name, const std::string& field) {
  if (name.empty() || name.size() > kMaxStoredName) {
    throw ConfigError(field, "must be 1 to " + std::to_string(kMaxStoredName) + " characters");
  }
  for (char c : name) {
    // '~' is left out on purpose: derived names ("calm~1a2b3c4d") never collide with stored ones.
    if (!NameChar(c)) throw ConfigError(field, "may hold only letters, digits, '.', '_' and '-'");
  }
  if (name[0] == '.' || name[0] == '_' || name[0] == '-') {
    throw ConfigError(field, "must start with a letter or a digit");
  }
  if (IsBuiltinScenario(name)) throw ConfigError(field, "'" + name + "' is a built-in scenario's name (reserved)");
}

std::optional<Scenario> LoadStoredScenario(db::Database& database, const std::string& name) {
  const std::optional<db::ScenarioRow> row = db::GetScenario(database.connection(), name);
  if (!row) return std::nullopt;
  // Stored complete (ScenarioToJson), so reading it needs no other scenario.
  return ScenarioFromJson(json::parse(row->spec_json), ScenarioCatalog(), "scenario");
}

ScenarioLookup StoredScenarioLookup(std::function<db::Database&()> db) {
  return [db = std::move(db)](const std::string& name) -> std::optional<Scenario> {
    // Only names a user could have stored reach the database.
    for (char c : name) {
      if (!NameChar(c)) return std::nullopt;
    }
    if (name.empty() || name.size() > kMaxStoredName) return std::nullopt;
    return LoadStoredScenario(db(), name);
  };
}

Scenario StoredScenarioFromBody(const json& body, const ScenarioCatalog& catalog, const std::string& path_name) {
  if (!body.is_object()) throw ConfigError("scenario", std::string("must be an object, got ") + body.type_name());
  json j = body;
  if (!path_name.empty()) {
    if (j.contains("name") && j["name"] != path_name) {
      throw ConfigError("scenario.name", "must be absent or equal the name in the path ('" + path_name + "')");
    }
    j["name"] = path_name;
  } else if (!j.contains("name")) {
    throw ConfigError("scenario.name", "is required: a stored scenario needs a name of its own");
  }
  if (j["name"].is_string()) ValidateStoredScenarioName(j["name"].get<std::string>(), "scenario.name");
  return ScenarioFromJson(j, catalog, "scenario");
}

json ScenarioItemJson(const Scenario& s, bool builtin, const db::ScenarioRow* row) {
  json j = ScenarioToJson(s);
  j["builtin"] = builtin;
  if (row != nullptr) {
    j["created_at"] = db::FormatTimeMs(row->created_at_ms);
    j["updated_at"] = db::FormatTimeMs(row->updated_at_ms);
  }
  return j;
}

json ListScenarioItems(db::Database& database) {
  json items = json::array();
  for (const std::string& name : ScenarioNames()) items.push_back(ScenarioItemJson(FindScenario(name), true));
  for (const db::ScenarioRow& row : db::ListScenarios(database.connection())) {
    items.push_back(ScenarioItemJson(ScenarioFromJson(json::parse(row.spec_json), ScenarioCatalog(), "scenario"), false, &row));
  }
  return items;
}

}  // namespace vt
