#pragma once
/// Controllers by name: their schema and a factory. One table, so adding a
/// controller is one line in controller_registry.cpp.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "controller.h"

namespace vt {

struct ControllerInfo {
  std::string name;
  std::string summary;
  ParamSchema schema;
  /// Builds a controller from validated values and the raw config (for tables).
  std::function<std::unique_ptr<Controller>(const ParamValues&, const ControllerConfig&)> make;
};

const std::vector<ControllerInfo>& Controllers();
/// Throws ConfigError("controller", ...) listing the known names.
const ControllerInfo& FindController(const std::string& name);
/// Validates the config (ConfigError naming "controller" or "params.<name>") and builds it.
std::unique_ptr<Controller> MakeController(const ControllerConfig& config);

}  // namespace vt
