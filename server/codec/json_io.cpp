#include "server/codec/json_io.h"

#include <cmath>

#include "engine/config_error.h"

namespace vt {
namespace {

const char* TypeName(const json& j) { return j.type_name(); }

void RequireObject(const json& j, const std::string& field) {
  if (!j.is_object()) throw ConfigError(field, std::string("must be an object, got ") + TypeName(j));
}

Vec3 Vec3FromJson(const json& j, const std::string& field) {
  if (!j.is_array() || j.size() != 3) throw ConfigError(field, "must be an array of 3 numbers");
  Vec3 v;
  for (int i = 0; i < 3; ++i) v(i) = NumberFromJson(j[i], field + "[" + std::to_string(i) + "]");
  return v;
}

std::string StringFromJson(const json& j, const std::string& field) {
  if (!j.is_string()) throw ConfigError(field, std::string("must be a string, got ") + TypeName(j));
  return j.get<std::string>();
}

void VesselFromJson(VesselParams& v, const json& j, const std::string& field) {
  RequireObject(j, field);
  for (const auto& [key, value] : j.items()) {
    const std::string f = field + "." + key;
    if (key == "name") v.name = StringFromJson(value, f);
    else if (key == "m11") v.m11 = NumberFromJson(value, f);
    else if (key == "m22") v.m22 = NumberFromJson(value, f);
    else if (key == "m33") v.m33 = NumberFromJson(value, f);
    else if (key == "d11") v.d11 = NumberFromJson(value, f);
    else if (key == "d22") v.d22 = NumberFromJson(value, f);
    else if (key == "d23") v.d23 = NumberFromJson(value, f);
    else if (key == "d32") v.d32 = NumberFromJson(value, f);
    else if (key == "d33") v.d33 = NumberFromJson(value, f);
    else throw ConfigError(f, "unknown field");
  }
}

void ReferenceFromJson(ReferenceSpec& r, const json& j, const std::string& field) {
  RequireObject(j, field);
  for (const auto& [key, value] : j.items()) {
    const std::string f = field + "." + key;
    if (key == "kind") r.kind = ParseReferenceKind(StringFromJson(value, f), f);
    else if (key == "radius") r.radius = NumberFromJson(value, f);
    else if (key == "rate") r.rate = NumberFromJson(value, f);
    else if (key == "x0") r.x0 = NumberFromJson(value, f);
    else if (key == "y0") r.y0 = NumberFromJson(value, f);
    else if (key == "psi0") r.psi0 = NumberFromJson(value, f);
    else if (key == "speed") r.speed = NumberFromJson(value, f);
    else throw ConfigError(f, "unknown field");
  }
}

DisturbanceSpec DisturbanceFromJson(const json& j, const std::string& field) {
  if (j.is_null()) return NoDisturbance();
  RequireObject(j, field);
  DisturbanceSpec d;
  for (const auto& [key, value] : j.items()) {
    if (key == "preset") {
      const std::string p = StringFromJson(value, field + ".preset");
      if (p == "none") d = NoDisturbance();
      else if (p == "paper-case1") d = PaperDisturbance(1.0);
      else if (p == "paper-case2") d = PaperDisturbance(10.0);
      else throw ConfigError(field + ".preset", "unknown preset '" + p + "' (none, paper-case1, paper-case2)");
    } else if (key != "axes") {
      throw ConfigError(field + "." + key, "unknown field");
    }
  }
  if (!j.contains("axes")) return d;
  const json& axes = j["axes"];
  if (!axes.is_array() || axes.size() != 3) throw ConfigError(field + ".axes", "must be an array of 3 axis objects");
  for (int i = 0; i < 3; ++i) {
    const std::string fa = field + ".axes[" + std::to_string(i) + "]";
    RequireObject(axes[i], fa);
    AxisSignal a;
    for (const auto& [key, value] : axes[i].items()) {
      if (key == "constant") {
        a.constant = NumberFromJson(value, fa + ".constant");
      } else if (key == "harmonics") {
        if (!value.is_array()) throw ConfigError(fa + ".harmonics", "must be an array");
        if (value.size() > 64) throw ConfigError(fa + ".harmonics", "at most 64 harmonics per axis");
        for (size_t k = 0; k < value.size(); ++k) {
          const std::string fh = fa + ".harmonics[" + std::to_string(k) + "]";
          RequireObject(value[k], fh);
          Harmonic h;
          for (const auto& [hk, hv] : value[k].items()) {
            if (hk == "omega") h.omega = NumberFromJson(hv, fh + ".omega");
            else if (hk == "sin_amp") h.sin_amp = NumberFromJson(hv, fh + ".sin_amp");
            else if (hk == "cos_amp") h.cos_amp = NumberFromJson(hv, fh + ".cos_amp");
            else throw ConfigError(fh + "." + hk, "unknown field");
          }
          a.harmonics.push_back(h);
        }
      } else {
        throw ConfigError(fa + "." + key, "unknown field");
      }
    }
    d.axes[i] = a;
  }
  return d;
}

json DisturbanceToJson(const DisturbanceSpec& d) {
  json axes = json::array();
  for (const AxisSignal& a : d.axes) {
    json hs = json::array();
    for (const Harmonic& h : a.harmonics) hs.push_back({{"omega", h.omega}, {"sin_amp", h.sin_amp}, {"cos_amp", h.cos_amp}});
    axes.push_back({{"constant", a.constant}, {"harmonics", hs}});
  }
  return {{"axes", axes}};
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

static json ScenarioFieldsToJson(const Scenario& s);

static json VesselToJson(const VesselParams& v) {
  return {{"name", v.name}, {"m11", v.m11}, {"m22", v.m22}, {"m33", v.m33}, {"d11", v.d11},
          {"d22", v.d22},   {"d23", v.d23}, {"d32", v.d32}, {"d33", v.d33}};
}

json ScenarioToJson(const Scenario& s) {
  json j = ScenarioFieldsToJson(s);
  // The controller's own model only when it differs from the plant's (an ensemble sample's perturbed plant).
  if (s.controller_vessel) j["controller_vessel"] = VesselToJson(*s.controller_vessel);
  return j;
}

static json ScenarioFieldsToJson(const Scenario& s) {
  const VesselParams& v = s.vessel;
  const ReferenceSpec& r = s.reference;
  return {
      {"name", s.name},
      {"description", s.description},
      {"vessel", {{"name", v.name}, {"m11", v.m11}, {"m22", v.m22}, {"m33", v.m33}, {"d11", v.d11},
                  {"d22", v.d22}, {"d23", v.d23}, {"d32", v.d32}, {"d33", v.d33}}},
      {"reference", {{"kind", ReferenceKindName(r.kind)}, {"radius", r.radius}, {"rate", r.rate}, {"x0", r.x0},
                     {"y0", r.y0}, {"psi0", r.psi0}, {"speed", r.speed}}},
      {"disturbance", DisturbanceToJson(s.disturbance)},
      {"theta", Vec3ToJson(s.theta)},
      {"eta0", Vec3ToJson(s.eta0)},
      {"nu0", Vec3ToJson(s.nu0)},
      {"tau_max", Vec3ToJson(s.tau_max)},
      {"tau_min", Vec3ToJson(s.tau_min)},
      {"T", s.T},
      {"h", s.h},
      {"settle_time", s.settle_time},
  };
}

void ApplyScenarioOverrides(Scenario& s, const json& j, const std::string& field) {
  RequireObject(j, field);
  for (const auto& [key, value] : j.items()) {
    const std::string f = field + "." + key;
    if (key == "base") continue;
    if (key == "name") s.name = StringFromJson(value, f);
    else if (key == "description") s.description = StringFromJson(value, f);
    else if (key == "vessel") VesselFromJson(s.vessel, value, f);
    else if (key == "controller_vessel") {
      VesselParams model = s.controller_vessel.value_or(s.vessel);
      VesselFromJson(model, value, f);
      s.controller_vessel = model;
    }
    else if (key == "reference") ReferenceFromJson(s.reference, value, f);
    else if (key == "disturbance") s.disturbance = DisturbanceFromJson(value, f);
    else if (key == "theta") s.theta = Vec3FromJson(value, f);
    else if (key == "eta0") s.eta0 = Vec3FromJson(value, f);
    else if (key == "nu0") s.nu0 = Vec3FromJson(value, f);
    else if (key == "tau_max") s.tau_max = Vec3FromJson(value, f);
    else if (key == "tau_min") s.tau_min = Vec3FromJson(value, f);
    else if (key == "T") s.T = NumberFromJson(value, f);
    else if (key == "h") s.h = NumberFromJson(value, f);
    else if (key == "settle_time") s.settle_time = NumberFromJson(value, f);
    else throw ConfigError(f, "unknown field");
  }
}

Scenario ScenarioFromJson(const json& j, const std::string& field) {
  if (j.is_string()) return FindScenario(j.get<std::string>());
  RequireObject(j, field);
  Scenario s;
  if (j.contains("base")) {
    const std::string base = StringFromJson(j["base"], field + ".base");
    try {
      s = FindScenario(base);
    } catch (const ConfigError& e) {
      throw ConfigError(field + ".base", e.message());
    }
  } else {
    s = FindScenario("paper-case1");
  }
  ApplyScenarioOverrides(s, j, field);
  return s;
}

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
