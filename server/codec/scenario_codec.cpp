#include "server/codec/scenario_codec.h"

#include <cmath>
#include <cstdio>

#include "engine/config_error.h"
#include "engine/vessels.h"
#include "server/codec/scenario_fields.h"

namespace vt {
namespace {

using fields::Field;
using fields::Type;

std::string Index(const std::string& path, size_t i) { return path + "[" + std::to_string(i) + "]"; }

void RequireObject(const json& j, const std::string& path) {
  if (!j.is_object()) throw ConfigError(path, std::string("must be an object, got ") + j.type_name());
}

std::string ReadString(const json& j, const std::string& path, size_t max_length) {
  if (!j.is_string()) throw ConfigError(path, std::string("must be a string, got ") + j.type_name());
  std::string s = j.get<std::string>();
  if (s.size() > max_length) throw ConfigError(path, "at most " + std::to_string(max_length) + " characters");
  return s;
}

std::string Interval(double lo, double hi, bool exclusive_lo) {
  return std::string(exclusive_lo ? "(" : "[") + FormatNumber(lo) + ", " + FormatNumber(hi) + "]";
}

template <class T>
double ReadBounded(const Field<T>& f, const json& j, const std::string& path) {
  if (!j.is_number()) throw ConfigError(path, std::string("must be a number, got ") + j.type_name());
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw ConfigError(path, "must be a finite number");
  if (v < f.min || v > f.max || (f.exclusive_min && v == f.min)) {
    throw ConfigError(path, "must be in " + Interval(f.min, f.max, f.exclusive_min) + ", got " + FormatNumber(v));
  }
  if (f.type == Type::kInteger && v != std::floor(v)) {
    throw ConfigError(path, "must be an integer, got " + FormatNumber(v));
  }
  return v;
}

template <class T>
void ReadField(const Field<T>& f, T& target, const json& j, const std::string& path) {
  if (f.vec) {
    if (!j.is_array() || j.size() != 3) throw ConfigError(path, "must be an array of 3 numbers");
    Vec3 v;
    for (size_t i = 0; i < 3; ++i) v(static_cast<int>(i)) = ReadBounded(f, j[i], Index(path, i));
    target.*f.vec = v;
  } else if (f.seed) {
    const double v = ReadBounded(f, j, path);
    target.*f.seed = j.is_number_unsigned() ? j.get<std::uint64_t>() : static_cast<std::uint64_t>(v);
  } else if (f.integer) {
    target.*f.integer = static_cast<int>(ReadBounded(f, j, path));
  } else {
    target.*f.number = ReadBounded(f, j, path);
  }
}

template <class T>
json WriteField(const Field<T>& f, const T& source) {
  if (f.vec) {
    const Vec3& v = source.*f.vec;
    return json::array({v(0), v(1), v(2)});
  }
  if (f.seed) return source.*f.seed;
  if (f.integer) return source.*f.integer;
  return source.*f.number;
}

/// Handles keys that are not numeric fields of the table; false = not one of them.
using ExtraKey = std::function<bool(const std::string& key, const json& value, const std::string& path)>;

/// Reads the numeric fields of `table` (those of `kind_bit`), handing other
/// keys to `extra`; a complete object must give every required field.
template <class T>
void ReadFields(T& target, const json& j, const std::string& path, const std::vector<Field<T>>& table,
                bool complete, const ExtraKey& extra = nullptr, unsigned kind_bit = ~0u,
                const char* kind_name = nullptr) {
  RequireObject(j, path);
  for (const auto& [key, value] : j.items()) {
    const std::string f = path + "." + key;
    if (extra && extra(key, value, f)) continue;
    if (const Field<T>* field = fields::FindField(table, key, kind_bit)) {
      ReadField(*field, target, value, f);
    } else if (kind_name != nullptr && fields::FindField(table, key) != nullptr) {
      throw ConfigError(f, std::string("is not a field of a '") + kind_name + "' reference");
    } else {
      throw ConfigError(f, "unknown field");
    }
  }
  if (!complete) return;
  for (const Field<T>& field : table) {
    const bool needed = kind_name != nullptr ? (field.required_kinds & kind_bit) != 0 : field.required;
    if (needed && !j.contains(field.key)) {
      throw ConfigError(path + "." + field.key,
                        kind_name != nullptr ? std::string("is required for a '") + kind_name + "' reference"
                                             : std::string("is required"));
    }
  }
}

template <class T>
void WriteFields(json& out, const T& source, const std::vector<Field<T>>& table, unsigned kind_bit = ~0u) {
  for (const Field<T>& f : table) {
    if ((f.kinds & kind_bit) != 0) out[f.key] = WriteField(f, source);
  }
}

/// An array of complete objects of `table` (waypoints, table rows, harmonics).
template <class T>
std::vector<T> ReadList(const json& j, const std::string& path, const std::vector<Field<T>>& table, size_t max_items) {
  if (!j.is_array()) throw ConfigError(path, std::string("must be an array, got ") + j.type_name());
  if (j.size() > max_items) throw ConfigError(path, "at most " + std::to_string(max_items) + " items");
  std::vector<T> out(j.size());
  for (size_t i = 0; i < j.size(); ++i) ReadFields(out[i], j[i], Index(path, i), table, true);
  return out;
}

template <class T>
json WriteList(const std::vector<T>& items, const std::vector<Field<T>>& table) {
  json out = json::array();
  for (const T& item : items) {
    json o = json::object();
    WriteFields(o, item, table);
    out.push_back(o);
  }
  return out;
}

// ---- vessel ----

VesselParams ReadVessel(const VesselParams& start, const json& j, const std::string& path, bool complete) {
  if (j.is_string()) {
    try {
      return FindVessel(j.get<std::string>(), path).params;
    } catch (const ConfigError& e) {
      throw ConfigError(path, e.message());
    }
  }
  VesselParams v = complete ? fields::BlankVessel() : start;
  ReadFields(v, j, path, fields::VesselFields(), complete, [&](const std::string& key, const json& value, const std::string& f) {
    if (key != "name") return false;
    v.name = ReadString(value, f, 64);
    return true;
  });
  return v;
}

json WriteVessel(const VesselParams& v) {
  json out = {{"name", v.name}};
  WriteFields(out, v, fields::VesselFields());
  return out;
}

// ---- reference ----

ReferenceSpec ReadReference(const ReferenceSpec& start, const json& j, const std::string& path, bool complete) {
  RequireObject(j, path);
  ReferenceSpec::Kind kind = start.kind;
  if (j.contains("kind")) kind = ParseReferenceKind(ReadString(j["kind"], path + ".kind", 64), path + ".kind");
  else if (complete) throw ConfigError(path + ".kind", "is required");
  // Another kind than the base's is a new reference: its required fields
  // must be given, the others take their defaults, not the old kind's values.
  const bool whole = complete || kind != start.kind;
  ReferenceSpec r = whole ? fields::BlankReference(kind) : start;
  const unsigned bit = fields::Bit(kind);
  const char* kind_name = ReferenceKindName(kind);
  ReadFields(
      r, j, path, fields::ReferenceFields(), whole,
      [&](const std::string& key, const json& value, const std::string& f) {
        if (key == "kind") return true;
        if (key == "waypoints" && kind == ReferenceSpec::Kind::kWaypoints) {
          r.waypoints = ReadList(value, f, fields::WaypointFields(), fields::kMaxPoints);
          return true;
        }
        if (key == "table" && kind == ReferenceSpec::Kind::kTable) {
          r.table = ReadList(value, f, fields::TableRowFields(), fields::kMaxPoints);
          return true;
        }
        if (key == "waypoints" || key == "table") {
          throw ConfigError(f, std::string("is not a field of a '") + kind_name + "' reference");
        }
        return false;
      },
      bit, kind_name);
  if (whole && kind == ReferenceSpec::Kind::kWaypoints && !j.contains("waypoints")) {
    throw ConfigError(path + ".waypoints", "is required for a 'waypoints' reference");
  }
  if (whole && kind == ReferenceSpec::Kind::kTable && !j.contains("table")) {
    throw ConfigError(path + ".table", "is required for a 'table' reference");
  }
  return r;
}

json WriteReference(const ReferenceSpec& r) {
  json out = {{"kind", ReferenceKindName(r.kind)}};
  WriteFields(out, r, fields::ReferenceFields(), fields::Bit(r.kind));
  if (r.kind == ReferenceSpec::Kind::kWaypoints) out["waypoints"] = WriteList(r.waypoints, fields::WaypointFields());
  if (r.kind == ReferenceSpec::Kind::kTable) out["table"] = WriteList(r.table, fields::TableRowFields());
  return out;
}

// ---- disturbance ----

AxisSignal ReadAxis(const json& j, const std::string& path) {
  AxisSignal a;
  ReadFields(a, j, path, fields::AxisFields(), true, [&](const std::string& key, const json& value, const std::string& f) {
    if (key != "harmonics") return false;
    a.harmonics = ReadList(value, f, fields::HarmonicFields(), fields::kMaxHarmonics);
    return true;
  });
  return a;
}

DisturbanceSpec ReadDisturbance(const DisturbanceSpec& start, const json& j, const std::string& path, bool complete) {
  if (j.is_null()) return NoDisturbance();
  RequireObject(j, path);
  DisturbanceSpec d = complete ? NoDisturbance() : start;
  if (j.contains("preset")) {
    const std::string p = ReadString(j["preset"], path + ".preset", 64);
    if (p == "none") d = NoDisturbance();
    else if (p == "paper-case1") d = PaperDisturbance(1.0);
    else if (p == "paper-case2") d = PaperDisturbance(10.0);
    else throw ConfigError(path + ".preset", "unknown preset '" + p + "' (none, paper-case1, paper-case2)");
    complete = true;  // a preset replaces everything; the components given beside it are added whole
  }
  for (const auto& [key, value] : j.items()) {
    const std::string f = path + "." + key;
    if (key == "preset") continue;
    if (key == "axes") {
      if (!value.is_array() || value.size() != 3) throw ConfigError(f, "must be an array of 3 axis objects");
      for (size_t i = 0; i < 3; ++i) d.axes[i] = ReadAxis(value[i], Index(f, i));
    } else if (key == "gauss_markov") {
      if (complete) d.gauss_markov = fields::BlankGaussMarkov();
      ReadFields(d.gauss_markov, value, f, fields::GaussMarkovFields(), complete);
    } else if (key == "waves") {
      if (complete) d.waves = fields::BlankWaves();
      ReadFields(d.waves, value, f, fields::WaveFields(), complete);
    } else if (key == "current") {
      if (complete) d.current = fields::BlankCurrent();
      ReadFields(d.current, value, f, fields::CurrentFields(), complete);
    } else {
      throw ConfigError(f, "unknown field");
    }
  }
  return d;
}

json WriteDisturbance(const DisturbanceSpec& d) {
  json axes = json::array();
  for (const AxisSignal& a : d.axes) {
    json o = json::object();
    WriteFields(o, a, fields::AxisFields());
    o["harmonics"] = WriteList(a.harmonics, fields::HarmonicFields());
    axes.push_back(o);
  }
  json gm = json::object(), waves = json::object(), current = json::object();
  WriteFields(gm, d.gauss_markov, fields::GaussMarkovFields());
  WriteFields(waves, d.waves, fields::WaveFields());
  WriteFields(current, d.current, fields::CurrentFields());
  return {{"axes", axes}, {"gauss_markov", gm}, {"waves", waves}, {"current", current}};
}

// ---- the scenario ----

/// Reads every key of a scenario object into s; `complete` as the table says.
/// Returns whether the object gave a name.
bool ReadScenarioFields(Scenario& s, const json& j, const std::string& path, bool complete) {
  bool named = false;
  // The plant first: a partial controller_vessel starts from it.
  if (j.contains("vessel")) s.vessel = ReadVessel(s.vessel, j["vessel"], path + ".vessel", complete);
  ReadFields(s, j, path, fields::ScenarioNumberFields(), complete,
             [&](const std::string& key, const json& value, const std::string& f) {
               if (key == "base" || key == "vessel") return true;
               if (key == "modified") {
                 if (!value.is_boolean()) throw ConfigError(f, std::string("must be a boolean, got ") + value.type_name());
                 return true;  // written by ScenarioToJson as a note; the name says it
               }
               if (key == "derived_from") {
                 ReadString(value, f, fields::kMaxNameLength);
                 return true;  // a note as well
               }
               if (key == "name") {
                 s.name = ReadString(value, f, fields::kMaxNameLength);
                 if (s.name.empty()) throw ConfigError(f, "must not be empty");
                 named = true;
               } else if (key == "description") {
                 s.description = ReadString(value, f, fields::kMaxDescriptionLength);
               } else if (key == "controller_vessel") {
                 if (value.is_null()) s.controller_vessel.reset();
                 else s.controller_vessel = ReadVessel(s.controller_vessel.value_or(s.vessel), value, f, false);
               } else if (key == "reference") {
                 s.reference = ReadReference(s.reference, value, f, complete);
               } else if (key == "disturbance") {
                 s.disturbance = ReadDisturbance(s.disturbance, value, f, complete);
               } else {
                 return false;
               }
               return true;
             });
  if (complete) {
    if (!named) throw ConfigError(path + ".name", "is required for a scenario without base");
    for (const char* key : {"vessel", "reference"}) {
      if (!j.contains(key)) throw ConfigError(path + "." + key, "is required for a scenario without base");
    }
  }
  return named;
}

/// A changed scenario without a name of its own is named after its base.
void NameIfDerived(Scenario& s, const Scenario& base, bool named) {
  if (named || ScenarioContent(s) == ScenarioContent(base)) return;
  s.name = ScenarioRootName(base.name) + "~" + ScenarioContentHash(s);
}

/// The engine names fields bare ("vessel.m23"): put them under `path`.
void ValidateUnder(const Scenario& s, const std::string& path) {
  try {
    ValidateScenario(s);
  } catch (const ConfigError& e) {
    throw ConfigError(path + "." + e.field(), e.message());
  }
}

}  // namespace

bool IsBuiltinScenario(const std::string& name) {
  for (const std::string& n : ScenarioNames()) {
    if (n == name) return true;
  }
  return false;
}

std::string ScenarioRootName(const std::string& name) { return name.substr(0, name.find('~')); }

json ScenarioContent(const Scenario& s) {
  json j = ScenarioToJson(s);
  for (const char* key : {"name", "description", "modified", "derived_from", "T", "h", "settle_time"}) j.erase(key);
  return j;
}

std::string ScenarioContentHash(const Scenario& s) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a, 64 bit
  for (unsigned char c : ScenarioContent(s).dump()) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return std::string(out, 8);
}

json ScenarioToJson(const Scenario& s) {
  json j = {{"name", s.name}, {"description", s.description}};
  if (s.name.find('~') != std::string::npos) {
    j["modified"] = true;
    j["derived_from"] = ScenarioRootName(s.name);
  }
  j["vessel"] = WriteVessel(s.vessel);
  if (s.controller_vessel) j["controller_vessel"] = WriteVessel(*s.controller_vessel);
  j["reference"] = WriteReference(s.reference);
  j["disturbance"] = WriteDisturbance(s.disturbance);
  WriteFields(j, s, fields::ScenarioNumberFields());
  return j;
}

void ApplyScenarioOverrides(Scenario& s, const json& j, const std::string& field) {
  const Scenario before = s;
  RequireObject(j, field);
  const bool named = ReadScenarioFields(s, j, field, false);
  NameIfDerived(s, before, named);
}

Scenario ScenarioFromJson(const json& j, const ScenarioCatalog& catalog, const std::string& field) {
  if (j.is_string()) return catalog.Resolve(j.get<std::string>(), field);
  RequireObject(j, field);
  Scenario s;
  if (j.contains("base")) {
    const Scenario base = catalog.Resolve(ReadString(j["base"], field + ".base", fields::kMaxNameLength), field + ".base");
    s = base;
    const bool named = ReadScenarioFields(s, j, field, false);
    NameIfDerived(s, base, named);
  } else {
    s = fields::BlankScenario();
    ReadScenarioFields(s, j, field, true);
  }
  ValidateUnder(s, field);
  // A built-in's name means that built-in: a different scenario needs its own.
  if (IsBuiltinScenario(s.name) && ScenarioContent(s) != ScenarioContent(FindScenario(s.name))) {
    throw ConfigError(field + ".name", "'" + s.name +
                                           "' is a built-in scenario and this one differs from it: give it a "
                                           "name of its own (or leave name out to have one derived)");
  }
  return s;
}

}  // namespace vt
