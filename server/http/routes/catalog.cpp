// The controller catalogue: each controller with its parameter schema.
#include "engine/config_error.h"
#include "engine/controller_registry.h"
#include "server/codec/json_io.h"
#include "server/http/errors.h"
#include "server/http/request.h"
#include "server/http/routes/routes.h"

namespace vt {

void HandleListControllers(ApiContext&, const Request&, Response& res) {
  json items = json::array();
  for (const ControllerInfo& c : Controllers()) items.push_back(ControllerInfoToJson(c));
  SendJson(res, {{"items", items}});
}

void HandleGetController(ApiContext&, const Request& req, Response& res) {
  const std::string name = req.matches[1];
  try {
    SendJson(res, ControllerInfoToJson(FindController(name)));
  } catch (const ConfigError& e) {
    throw ApiError(ErrorCode::kNotFound, e.message(), "name");
  }
}

}  // namespace vt
