#pragma once
/// JSON <-> engine types, shared by the CLI and the HTTP API. Parsing errors are
/// vt::ConfigError naming the field by its dotted path ("scenario.reference.rate").
#include <nlohmann/json.hpp>

#include "engine/controller_registry.h"
#include "engine/metrics.h"
#include "engine/scenario.h"
#include "engine/simulator.h"
#include "server/codec/scenario_codec.h"

namespace vt {

using nlohmann::json;

json Vec3ToJson(const Vec3& v);
json AxisToJson(const Axis3& a);

// ScenarioToJson, ScenarioFromJson, ApplyScenarioOverrides: scenario_codec.h.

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
