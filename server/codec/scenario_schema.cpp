#include "server/codec/scenario_schema.h"

#include "engine/scenario.h"
#include "engine/vessels.h"
#include "server/codec/scenario_fields.h"

namespace vt {
namespace {

using fields::Field;
using fields::Type;
using oj = nlohmann::ordered_json;

oj Ref(const char* def) { return {{"$ref", std::string("#/$defs/") + def}}; }

/// A number's keywords: type, bounds, unit.
template <class T>
oj ScalarSchema(const Field<T>& f) {
  oj s = {{"type", f.type == Type::kInteger ? "integer" : "number"}};
  s[f.exclusive_min ? "exclusiveMinimum" : "minimum"] = f.min;
  s["maximum"] = f.max;
  return s;
}

template <class T>
oj FieldSchema(const Field<T>& f, bool required, const double* example = nullptr) {
  oj s = {{"title", f.title}, {"description", f.description}};
  const double value = example ? *example : f.default_value;
  oj v = f.type == Type::kInteger ? oj(static_cast<long long>(value)) : oj(value);
  if (f.type == Type::kVec3) {
    s["type"] = "array";
    s["items"] = ScalarSchema(f);
    s["minItems"] = 3;
    s["maxItems"] = 3;
    v = oj::array({value, value, value});
  } else {
    s.update(ScalarSchema(f));
  }
  if (required) s["examples"] = oj::array({v});
  else s["default"] = v;
  if (*f.unit != '\0') s["x-unit"] = f.unit;
  return s;
}

/// An object of the table's fields (of one reference kind); `complete`
/// lists the required ones.
template <class T>
oj ObjectSchema(const std::vector<Field<T>>& table, bool complete, const char* title, const char* description,
                unsigned kind_bit = ~0u, bool by_kind = false) {
  oj props = oj::object();
  oj required = oj::array();
  for (const Field<T>& f : table) {
    if ((f.kinds & kind_bit) == 0 || props.contains(f.key)) continue;
    const bool needed = by_kind ? (f.required_kinds & kind_bit) != 0 : f.required;
    props[f.key] = FieldSchema(f, needed);
    if (complete && needed) required.push_back(f.key);
  }
  oj s = {{"type", "object"}, {"title", title}, {"description", description}, {"properties", props}};
  if (!required.empty()) s["required"] = required;
  s["additionalProperties"] = false;
  return s;
}

oj VesselSchema(bool complete) {
  const VesselParams example = FindVessel("cybership2").params;
  oj props = {{"name", {{"type", "string"}, {"maxLength", 64}, {"title", "Vessel name"},
                        {"description", "a label for the vessel"}, {"default", "custom"}}}};
  oj required = oj::array();
  for (const Field<VesselParams>& f : fields::VesselFields()) {
    const double value = example.*f.number;
    props[f.key] = FieldSchema(f, f.required, f.required ? &value : nullptr);
    if (complete && f.required) required.push_back(f.key);
  }
  oj s = {{"type", "object"},
          {"title", complete ? "Vessel" : "Vessel (override)"},
          {"description", complete ? "M = M_RB + M_A, linear and quadratic damping (docs/model.md)"
                                   : "fields to change of the base's vessel (or, for controller_vessel, of the plant's)"},
          {"properties", props}};
  if (!required.empty()) s["required"] = required;
  s["additionalProperties"] = false;
  return s;
}

oj VesselOrPreset(const char* def) {
  return {{"anyOf", oj::array({Ref(def), {{"type", "string"}, {"enum", VesselNames()}, {"title", "Built-in vessel"}}})}};
}

oj ListSchema(const char* def, size_t min_items, size_t max_items, const char* title, const char* description) {
  return {{"type", "array"}, {"title", title}, {"description", description}, {"items", Ref(def)},
          {"minItems", min_items}, {"maxItems", max_items}};
}

oj ReferenceKindSchema(ReferenceSpec::Kind kind) {
  using K = ReferenceSpec::Kind;
  const char* name = ReferenceKindName(kind);
  oj s = ObjectSchema(fields::ReferenceFields(), true, name, "", fields::Bit(kind), true);
  static const std::map<K, const char*> docs = {
      {K::kCircle, "x = x0 + R sin(w t), y = y0 + R (1 - cos(w t)), psi = w t (rotated by psi0)"},
      {K::kLine, "from (x0, y0) along psi0 at speed"},
      {K::kPoint, "station keeping at (x0, y0, psi0)"},
      {K::kLemniscate, "figure-eight x = a sin(w t), y = a/2 sin(2 w t), a = radius, rotated by psi0"},
      {K::kWaypoints, "from (x0, y0) through the waypoints at speed, smoothed (eta_d, its velocity and "
                      "acceleration continuous)"},
      {K::kLawnmower, "a survey of `legs` parallel legs, a waypoint path"},
      {K::kTable, "natural cubic splines through (t, x, y, psi) rows"},
  };
  s["description"] = docs.at(kind);
  oj props = {{"kind", {{"const", name}, {"title", "Kind"}}}};
  for (auto& [key, value] : s["properties"].items()) props[key] = value;
  if (kind == K::kWaypoints) {
    props["waypoints"] = ListSchema("waypoint", 1, fields::kMaxPoints, "Waypoints",
                                    "the points after the start (x0, y0); consecutive points differ");
  }
  if (kind == K::kTable) {
    props["table"] = ListSchema("table_row", 2, fields::kMaxPoints, "Rows", "(t, x, y, psi) rows, t increasing");
  }
  s["properties"] = props;
  oj required = {"kind"};
  for (const auto& r : s.value("required", oj::array())) required.push_back(r);
  if (kind == K::kWaypoints) required.push_back("waypoints");
  if (kind == K::kTable) required.push_back("table");
  s["required"] = required;
  return s;
}

oj KindNames() {
  oj names = oj::array();
  for (ReferenceSpec::Kind k : fields::ReferenceKinds()) names.push_back(ReferenceKindName(k));
  return names;
}

oj ReferencePatchSchema() {
  oj props = {{"kind", {{"type", "string"}, {"enum", KindNames()}, {"title", "Kind"},
                        {"description", "another kind than the base's starts a new reference: give its required fields"}}}};
  for (const Field<ReferenceSpec>& f : fields::ReferenceFields()) {
    if (!props.contains(f.key)) props[f.key] = FieldSchema(f, false);
  }
  props["speed"].erase("exclusiveMinimum");
  props["speed"]["minimum"] = -1e3;  // the line's bound; waypoint paths need > 0, checked with the kind
  props["waypoints"] = ListSchema("waypoint", 1, fields::kMaxPoints, "Waypoints", "waypoints kind only");
  props["table"] = ListSchema("table_row", 2, fields::kMaxPoints, "Rows", "table kind only");
  return {{"type", "object"},
          {"title", "Reference (override)"},
          {"description", "fields to change of the base's reference"},
          {"properties", props},
          {"additionalProperties", false}};
}

oj DisturbanceSchema(bool complete) {
  const char* suffix = complete ? "" : "_patch";
  oj props = {
      {"preset", {{"type", "string"}, {"enum", {"none", "paper-case1", "paper-case2"}}, {"title", "Preset"},
                  {"description", "start from the paper's eq. (66) / (67) harmonics (or none); replaces the base's"}}},
      {"axes", {{"type", "array"}, {"title", "Constant and harmonics"},
                {"description", "surge (N), sway (N), yaw (N m): b_i(t) = constant + sum sin_amp sin(omega t) + cos_amp cos(omega t)"},
                {"items", Ref("axis")}, {"minItems", 3}, {"maxItems", 3}}},
      {"gauss_markov", Ref((std::string("gauss_markov") + suffix).c_str())},
      {"waves", Ref((std::string("waves") + suffix).c_str())},
      {"current", Ref((std::string("current") + suffix).c_str())},
  };
  return {{"type", "object"},
          {"title", complete ? "Disturbance" : "Disturbance (override)"},
          {"description", "components add up; each left out is off (with a base: the base's)"},
          {"properties", props},
          {"additionalProperties", false}};
}

}  // namespace

nlohmann::ordered_json ScenarioJsonSchema() {
  oj props = {
      {"name", {{"type", "string"}, {"minLength", 1}, {"maxLength", fields::kMaxNameLength}, {"title", "Name"},
                {"description", "required without base; with a base and changes, left out = '<base>~<hash>'"}}},
      {"description", {{"type", "string"}, {"maxLength", fields::kMaxDescriptionLength}, {"title", "Description"},
                       {"default", ""}}},
      {"base", {{"type", "string"}, {"minLength", 1}, {"maxLength", fields::kMaxNameLength}, {"title", "Base"},
                {"description", "a built-in or stored scenario whose fields this object overrides"}}},
      {"modified", {{"type", "boolean"}, {"title", "Modified"},
                    {"description", "written by the server for a derived name; ignored on input"}}},
      {"derived_from", {{"type", "string"}, {"title", "Derived from"},
                        {"description", "written by the server for a derived name; ignored on input"}}},
      {"vessel", VesselOrPreset("vessel_patch")},
      {"controller_vessel", {{"anyOf", oj::array({Ref("vessel_patch"),
                                                  {{"type", "string"}, {"enum", VesselNames()}},
                                                  {{"type", "null"}}})},
                             {"title", "Controller's model"},
                             {"description", "the vessel the controller is given; fields left out are the plant's; "
                                             "null or absent = the plant's own (no model error)"}}},
      {"reference", Ref("reference_patch")},
      {"disturbance", {{"anyOf", oj::array({Ref("disturbance_patch"), {{"type", "null"}}})}}},
  };
  oj required = {"name", "vessel", "reference"};
  for (const Field<Scenario>& f : fields::ScenarioNumberFields()) {
    props[f.key] = FieldSchema(f, f.required);
    if (f.required) required.push_back(f.key);
  }
  oj refs = oj::array();
  for (ReferenceSpec::Kind k : fields::ReferenceKinds()) refs.push_back(ReferenceKindSchema(k));
  oj defs = {
      {"vessel", VesselSchema(true)},
      {"vessel_patch", VesselSchema(false)},
      {"reference", {{"title", "Reference"}, {"description", "eta_d(t), one of the kinds"}, {"oneOf", refs}}},
      {"reference_patch", ReferencePatchSchema()},
      {"waypoint", ObjectSchema(fields::WaypointFields(), true, "Waypoint", "")},
      {"table_row", ObjectSchema(fields::TableRowFields(), true, "Row", "")},
      {"disturbance", DisturbanceSchema(true)},
      {"disturbance_patch", DisturbanceSchema(false)},
      {"axis", [] {
         oj s = ObjectSchema(fields::AxisFields(), true, "Axis", "constant plus harmonics on one axis");
         s["properties"]["harmonics"] = ListSchema("harmonic", 0, fields::kMaxHarmonics, "Harmonics", "");
         return s;
       }()},
      {"harmonic", ObjectSchema(fields::HarmonicFields(), true, "Harmonic", "")},
      {"gauss_markov", ObjectSchema(fields::GaussMarkovFields(), true, "Gauss-Markov",
                                    "first-order Gauss-Markov process per axis (slowly varying loads), seeded")},
      {"gauss_markov_patch", ObjectSchema(fields::GaussMarkovFields(), false, "Gauss-Markov (override)", "")},
      {"waves", ObjectSchema(fields::WaveFields(), true, "Waves",
                             "wave-frequency loads from a JONSWAP spectrum, seeded phases")},
      {"waves_patch", ObjectSchema(fields::WaveFields(), false, "Waves (override)", "")},
      {"current", ObjectSchema(fields::CurrentFields(), true, "Current",
                               "irrotational constant ocean current, through the relative velocity")},
      {"current_patch", ObjectSchema(fields::CurrentFields(), false, "Current (override)", "")},
  };
  return {
      {"$schema", "https://json-schema.org/draft/2020-12/schema"},
      {"$id", "/api/schemas/scenario.json"},
      {"title", "Scenario"},
      {"description", "A vesseltune scenario (docs/scenarios.md): complete without base, a patch of a built-in or "
                      "stored scenario with one."},
      {"type", "object"},
      {"properties", props},
      {"additionalProperties", false},
      {"if", {{"required", {"base"}}}},
      {"else", {{"required", required},
                {"properties", {{"vessel", VesselOrPreset("vessel")},
                                {"reference", Ref("reference")},
                                {"disturbance", {{"anyOf", oj::array({Ref("disturbance"), {{"type", "null"}}})}}}}}}},
      {"$defs", defs},
  };
}

}  // namespace vt
