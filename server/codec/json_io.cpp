#include "server/codec/json_io.h"

#include <cmath>

#include "engine/config_error.h"

namespace vt {
namespace {

const char* TypeName(const json& j) { return j.type_name(); }

void RequireObject(const json& j, const std::string& field) {
  if (!j.is_object()) throw ConfigError(field, std::string("must be an object, got ") + TypeName(j));
}

}  // namespace

double NumberFromJson(const json& j, const std::string& field) {
  if (!j.is_number()) throw ConfigError(field, std::string("must be a number, got ") + TypeName(j));
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw ConfigError(field, "must be a finite number");
  return v;
}

json Vec3ToJson(const Vec3& v) { return json::array({v(0), v(1), v(2)}); }
json AxisToJson(const Axis3& a) { return json::array({a[0], a[1], a[2]}); }

json ParamSpecToJson(const ParamSpec& p) {
  return {{"name", p.name},   {"default", p.default_value}, {"min", p.min},         {"max", p.max},
          {"unit", p.unit},   {"doc", p.doc},               {"tunable", p.tunable}, {"scale", p.log_scale ? "log" : "linear"}};
}

json ControllerInfoToJson(const ControllerInfo& info) {
  json params = json::array();
  for (const ParamSpec& p : info.schema) params.push_back(ParamSpecToJson(p));
  return {{"name", info.name}, {"summary", info.summary}, {"params", params}};
}

std::map<std::string, double> ParamsFromJson(const json& j, const std::string& field) {
  std::map<std::string, double> out;
  if (j.is_null()) return out;
  RequireObject(j, field);
  for (const auto& [key, value] : j.items()) {
    if (value.is_boolean()) out[key] = value.get<bool>() ? 1.0 : 0.0;
    else out[key] = NumberFromJson(value, field + "." + key);
  }
  return out;
}

std::vector<TauSample> TauTableFromJson(const json& j, const std::string& field) {
  std::vector<TauSample> table;
  if (j.is_null()) return table;
  if (!j.is_array()) throw ConfigError(field, "must be an array of [t, tau_u, tau_v, tau_r] rows");
  for (size_t i = 0; i < j.size(); ++i) {
    const std::string f = field + "[" + std::to_string(i) + "]";
    if (!j[i].is_array() || j[i].size() != 4) throw ConfigError(f, "must be [t, tau_u, tau_v, tau_r]");
    TauSample s;
    s.t = NumberFromJson(j[i][0], f + "[0]");
    for (int a = 0; a < 3; ++a) s.tau(a) = NumberFromJson(j[i][a + 1], f + "[" + std::to_string(a + 1) + "]");
    table.push_back(s);
  }
  return table;
}

json MetricsToJson(const Metrics& m) {
  auto sum = [](const Axis3& a) { return a[0] + a[1] + a[2]; };
  json j = {
      {"itae", AxisToJson(m.itae)},
      {"itae_sum", sum(m.itae)},
      {"itae_vs_filtered", AxisToJson(m.itae_vs_filtered)},
      {"iae", AxisToJson(m.iae)},
      {"ise", AxisToJson(m.ise)},
      {"max_error_after_settle", AxisToJson(m.max_error_after_settle)},
      {"control_energy", AxisToJson(m.control_energy)},
      {"total_variation", AxisToJson(m.total_variation)},
      {"saturated_fraction", AxisToJson(m.saturated_fraction)},
      {"settle_time", m.settle_time},
      {"steps", m.steps},
      {"wall_ms", m.wall_ms},
      {"diverged", m.diverged},
  };
  if (m.diverged) j["diverged_at"] = m.diverged_at;
  return j;
}

Metrics MetricsFromJson(const json& j) {
  auto axis = [&](const char* key) {
    Axis3 a{};
    if (j.contains(key) && j[key].is_array() && j[key].size() == 3) {
      for (int i = 0; i < 3; ++i) a[i] = j[key][i].is_number() ? j[key][i].get<double>() : std::nan("");
    }
    return a;
  };
  Metrics m;
  m.itae = axis("itae");
  m.itae_vs_filtered = axis("itae_vs_filtered");
  m.iae = axis("iae");
  m.ise = axis("ise");
  m.max_error_after_settle = axis("max_error_after_settle");
  m.control_energy = axis("control_energy");
  m.total_variation = axis("total_variation");
  m.saturated_fraction = axis("saturated_fraction");
  m.settle_time = j.value("settle_time", 0.0);
  m.steps = j.value("steps", 0L);
  m.wall_ms = j.value("wall_ms", 0.0);
  m.diverged = j.value("diverged", false);
  if (j.contains("diverged_at") && j["diverged_at"].is_number()) m.diverged_at = j["diverged_at"].get<double>();
  return m;
}

json SimulationSummaryToJson(const Scenario& s, const ControllerConfig& c, const SimResult& r) {
  const ControllerInfo& info = FindController(c.name);
  const ParamValues values = ParamValues::Resolve(info.schema, c.params);
  return {
      {"scenario", s.name},
      {"controller", c.name},
      {"params", values.values()},
      {"metrics", MetricsToJson(r.metrics)},
      {"final", {{"eta", Vec3ToJson(r.final_state.head<3>())}, {"nu", Vec3ToJson(r.final_state.tail<3>())}}},
      {"steps", r.metrics.steps},
      {"wall_ms", r.metrics.wall_ms},
      {"samples", r.record.samples},
  };
}

}  // namespace vt
