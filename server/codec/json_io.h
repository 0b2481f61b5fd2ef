#pragma once
/// JSON <-> engine types, shared by the CLI and the HTTP API. Parsing errors are
/// vt::ConfigError naming the field by its dotted path ("scenario.reference.rate").
#include <nlohmann/json.hpp>

#include "engine/controller_registry.h"
#include "engine/metrics.h"
#include "engine/scenario.h"
#include "engine/simulator.h"

namespace vt {

using nlohmann::json;

json Vec3ToJson(const Vec3& v);
json AxisToJson(const Axis3& a);

json ScenarioToJson(const Scenario& s);
/// A scenario from a name ("paper-case1") or an object. An object may name a
/// "base" scenario (default "paper-case1") and override any of its fields;
/// unknown fields are errors. `field` prefixes error paths.
Scenario ScenarioFromJson(const json& j, const std::string& field = "scenario");
/// Applies {"T":..,"h":..,"settle_time":..} style overrides (any scenario field).
void ApplyScenarioOverrides(Scenario& s, const json& overrides, const std::string& field);

json ParamSpecToJson(const ParamSpec& p);
json ControllerInfoToJson(const ControllerInfo& info);

/// {"name":.., "params":{..}} or the pieces: a params object of numbers.
std::map<std::string, double> ParamsFromJson(const json& j, const std::string& field);
std::vector<TauSample> TauTableFromJson(const json& j, const std::string& field);

json MetricsToJson(const Metrics& m);
Metrics MetricsFromJson(const json& j);

/// The summary a script reads: metrics, final state, steps, wall time.
json SimulationSummaryToJson(const Scenario& s, const ControllerConfig& c, const SimResult& r);

/// Reads a finite number or throws ConfigError(field).
double NumberFromJson(const json& j, const std::string& field);

}  // namespace vt
