#pragma once
/// Controllers by name: their schema and a factory. One table, so adding a
/// controller is one line in controller_registry.cpp.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "controller.h"
#include "gain_context.h"

namespace vt {

struct ControllerInfo {
  std::string name;
  std::string summary;
  ParamSchema schema;  ///< with the study's defaults
  /// The schema with defaults (and gain bounds) derived for a scenario's vessel and reference.
  std::function<ParamSchema(const GainContext&)> schema_for;
  /// Builds a controller from validated values and the raw config (for tables).
  std::function<std::unique_ptr<Controller>(const ParamValues&, const ControllerConfig&)> make;
  /// The rules over its parameters a tuning spec may name (tlc: kinetic_bandwidth_ratio).
  std::vector<RatioRule> ratio_rules;
};

const std::vector<ControllerInfo>& Controllers();
/// Throws ConfigError("controller", ...) listing the known names.
const ControllerInfo& FindController(const std::string& name);
/// Validates the config (ConfigError naming "controller" or "params.<name>") and builds it
/// with the study's defaults for parameters it does not set.
std::unique_ptr<Controller> MakeController(const ControllerConfig& config);
/// The same with the defaults derived for the scenario (its controller model, reference and limits).
std::unique_ptr<Controller> MakeController(const ControllerConfig& config, const Scenario& scenario);
/// Every parameter's value for the scenario: its defaults, then the config's values.
ParamValues ResolveParams(const ControllerConfig& config, const Scenario& scenario);

}  // namespace vt
