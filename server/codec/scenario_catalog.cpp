#include "server/codec/scenario_catalog.h"

#include "engine/config_error.h"
#include "server/codec/scenario_codec.h"

namespace vt {

Scenario ScenarioCatalog::Resolve(const std::string& name, const std::string& field) const {
  if (IsBuiltinScenario(name)) return FindScenario(name);
  if (stored_) {
    if (std::optional<Scenario> s = stored_(name)) return *s;
  }
  std::string known;
  for (const std::string& n : ScenarioNames()) known += (known.empty() ? "" : ", ") + n;
  throw ConfigError(field, "unknown scenario '" + name + "' (built-in: " + known +
                               (stored_ ? "; or a stored one, see GET /api/scenarios)" : ")"));
}

}  // namespace vt
