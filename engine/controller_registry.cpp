#include "controller_registry.h"

#include "config_error.h"
#include "controllers/adsmc.h"
#include "controllers/backstepping.h"
#include "controllers/open_loop.h"
#include "controllers/pid.h"
#include "tlc/tlc_controller.h"
#include "tlc/tuning_rules.h"

namespace vt {

const std::vector<ControllerInfo>& Controllers() {
  static const std::vector<ControllerInfo> table = {
      {"tlc", "The paper's robust adaptive TLC: NTD, kinematic/kinetic TLC, ESO, MLP NN, robust term, anti-saturation",
       TlcController::Schema(), [](const GainContext& c) { return TlcController::Schema(c); },
       [](const ParamValues& p, const ControllerConfig&) { return std::make_unique<TlcController>(p); },
       tlc::TuningRules()},
      {"pid", "PID per body axis with clamping anti-windup", PidController::Schema(),
       [](const GainContext& c) { return PidController::Schema(c); },
       [](const ParamValues& p, const ControllerConfig&) { return std::make_unique<PidController>(p); }, {}},
      {"open_loop", "Given tau(t): constant or a linearly interpolated table", OpenLoopController::Schema(),
       [](const GainContext&) { return OpenLoopController::Schema(); },
       [](const ParamValues& p, const ControllerConfig& c) {
         return std::make_unique<OpenLoopController>(p, c.tau_table);
       },
       {}},
      {"backstepping", "Vector backstepping with integral action (paper ref. [46] kind)", BacksteppingController::Schema(),
       [](const GainContext& c) { return BacksteppingController::Schema(c); }, [](const ParamValues& p, const ControllerConfig&) { return std::make_unique<BacksteppingController>(p); }, {}},
      {"adsmc", "Adaptive dynamic-surface sliding mode (paper ref. [47] kind)", AdsmcController::Schema(),
       [](const GainContext& c) { return AdsmcController::Schema(c); }, [](const ParamValues& p, const ControllerConfig&) { return std::make_unique<AdsmcController>(p); }, {}},
  };
  return table;
}

const ControllerInfo& FindController(const std::string& name) {
  std::string known;
  for (const ControllerInfo& info : Controllers()) {
    if (info.name == name) return info;
    known += (known.empty() ? "" : ", ") + info.name;
  }
  throw ConfigError("controller", "unknown controller '" + name + "' (known: " + known + ")");
}

namespace {

const ControllerInfo& CheckedInfo(const ControllerConfig& config) {
  const ControllerInfo& info = FindController(config.name);
  if (!config.tau_table.empty() && info.name != "open_loop") {
    throw ConfigError("tau_table", "only the open_loop controller takes a table");
  }
  return info;
}

}  // namespace

std::unique_ptr<Controller> MakeController(const ControllerConfig& config) {
  const ControllerInfo& info = CheckedInfo(config);
  return info.make(ParamValues::Resolve(info.schema, config.params), config);
}

ParamValues ResolveParams(const ControllerConfig& config, const Scenario& scenario) {
  const ControllerInfo& info = CheckedInfo(config);
  return ParamValues::Resolve(info.schema_for(GainContextFor(scenario)), config.params);
}

std::unique_ptr<Controller> MakeController(const ControllerConfig& config, const Scenario& scenario) {
  return CheckedInfo(config).make(ResolveParams(config, scenario), config);
}

}  // namespace vt
