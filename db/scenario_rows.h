#pragma once
/// Stored (user) scenarios: one row per name with the scenario's JSON as it
/// was stored (server/store/scenario_storage.h gives it meaning). Free
/// functions on a connection, so the table stays apart from the run storage.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sqlite.h"

namespace db {

struct ScenarioRow {
  std::string name;
  std::string spec_json;
  int64_t created_at_ms{0};
  int64_t updated_at_ms{0};
};

/// false when the name is taken (nothing written).
bool InsertScenario(Connection& c, const std::string& name, const std::string& spec_json);
std::optional<ScenarioRow> GetScenario(Connection& c, const std::string& name);
/// Every stored scenario, by name.
std::vector<ScenarioRow> ListScenarios(Connection& c);
/// false when there is no such scenario.
bool UpdateScenario(Connection& c, const std::string& name, const std::string& spec_json);
bool DeleteScenario(Connection& c, const std::string& name);

}  // namespace db
