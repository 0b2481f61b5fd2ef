// The built-in scenarios.
#include "engine/config_error.h"
#include "engine/scenario.h"
#include "server/codec/json_io.h"
#include "server/http/errors.h"
#include "server/http/request.h"
#include "server/http/routes/routes.h"

namespace vt {

void HandleListScenarios(ApiContext&, const Request&, Response& res) {
  json items = json::array();
  for (const std::string& name : ScenarioNames()) items.push_back(ScenarioToJson(FindScenario(name)));
  SendJson(res, {{"items", items}});
}

void HandleGetScenario(ApiContext&, const Request& req, Response& res) {
  const std::string name = req.matches[1];
  try {
    SendJson(res, ScenarioToJson(FindScenario(name)));
  } catch (const ConfigError& e) {
    throw ApiError(ErrorCode::kNotFound, e.message(), "name");
  }
}

}  // namespace vt
