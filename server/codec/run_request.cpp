#include "server/codec/run_request.h"

#include <cmath>

#include "engine/config_error.h"
#include "engine/controller_registry.h"

namespace vt {
namespace {

constexpr size_t kMaxTags = 32;
constexpr size_t kMaxTagLength = 64;
constexpr size_t kMaxLabelLength = 200;

/// The first path segment of a scenario field ("vessel" of "vessel.m11").
std::string TopSegment(const std::string& field) { return field.substr(0, field.find_first_of(".[")); }

}  // namespace

void RequireKnownKeys(const json& body, std::initializer_list<const char*> allowed) {
  for (const auto& [key, value] : body.items()) {
    bool known = false;
    for (const char* a : allowed) known = known || key == a;
    if (!known) throw ConfigError(key, "unknown field");
  }
}

Scenario ScenarioFromRequest(const json& body, const ScenarioCatalog& catalog, const StepBudget& budget) {
  if (!body.contains("scenario")) throw ConfigError("scenario", "is required (a scenario name or object)");
  Scenario s = ScenarioFromJson(body["scenario"], catalog, "scenario");
  const json overrides = body.contains("overrides") ? body["overrides"] : json::object();
  if (!overrides.is_null()) ApplyScenarioOverrides(s, overrides, "overrides");
  // The engine names scenario fields bare ("h"): say where the client wrote them.
  const auto prefix_for = [&](const std::string& field) {
    return overrides.is_object() && overrides.contains(TopSegment(field)) ? "overrides." : "scenario.";
  };
  try {
    ValidateScenario(s);
  } catch (const ConfigError& e) {
    throw ConfigError(prefix_for(e.field()) + e.field(), e.message());
  }
  budget.CheckRun(s, prefix_for("T") + std::string("T"));
  return s;
}

std::vector<std::string> TagsFromJson(const json& j, const std::string& field) {
  std::vector<std::string> tags;
  if (j.is_null()) return tags;
  if (!j.is_array()) throw ConfigError(field, std::string("must be an array of strings, got ") + j.type_name());
  if (j.size() > kMaxTags) throw ConfigError(field, "at most " + std::to_string(kMaxTags) + " tags");
  for (size_t i = 0; i < j.size(); ++i) {
    const std::string f = field + "[" + std::to_string(i) + "]";
    if (!j[i].is_string()) throw ConfigError(f, std::string("must be a string, got ") + j[i].type_name());
    const std::string tag = j[i].get<std::string>();
    if (tag.empty() || tag.size() > kMaxTagLength) {
      throw ConfigError(f, "must be 1 to " + std::to_string(kMaxTagLength) + " characters");
    }
    tags.push_back(tag);
  }
  return tags;
}

std::string LabelFromJson(const json& j, const std::string& field) {
  if (j.is_null()) return "";
  if (!j.is_string()) throw ConfigError(field, std::string("must be a string, got ") + j.type_name());
  std::string label = j.get<std::string>();
  if (label.size() > kMaxLabelLength) throw ConfigError(field, "at most " + std::to_string(kMaxLabelLength) + " characters");
  return label;
}

int RecordEveryFromJson(const json& j, const std::string& field) {
  if (j.is_null()) return 1;
  const double v = NumberFromJson(j, field);
  if (v != std::floor(v) || v < 1 || v > 1'000'000) {
    throw ConfigError(field, "must be an integer in [1, 1000000], got " + FormatNumber(v));
  }
  return static_cast<int>(v);
}

bool SeriesFloat32FromJson(const json& j, const std::string& field) {
  if (j.is_null()) return false;
  if (!j.is_object()) throw ConfigError(field, std::string("must be an object, got ") + j.type_name());
  for (const auto& [key, value] : j.items()) {
    if (key != "series") throw ConfigError(field + "." + key, "is not a storage option (use series)");
  }
  if (!j.contains("series")) return false;
  const json& s = j["series"];
  if (s.is_string() && s.get<std::string>() == "float32") return true;
  if (s.is_string() && s.get<std::string>() == "lossless") return false;
  throw ConfigError(field + ".series", "must be \"lossless\" or \"float32\"");
}

RunRequest ParseRunRequest(const json& body, const ScenarioCatalog& catalog, const StepBudget& budget) {
  RequireKnownKeys(body, {"scenario", "controller", "params", "tau_table", "overrides", "tags", "label", "record_every",
                          "storage"});
  RunRequest r;
  r.scenario = ScenarioFromRequest(body, catalog, budget);
  if (!body.contains("controller")) throw ConfigError("controller", "is required (see GET /api/controllers)");
  if (!body["controller"].is_string()) {
    throw ConfigError("controller", std::string("must be a string, got ") + body["controller"].type_name());
  }
  r.controller.name = body["controller"].get<std::string>();
  r.controller.params = ParamsFromJson(body.value("params", json()), "params");
  r.controller.tau_table = TauTableFromJson(body.value("tau_table", json()), "tau_table");
  MakeController(r.controller, r.scenario);  // validates the name and every parameter against the schema for this scenario
  r.tags = TagsFromJson(body.value("tags", json()), "tags");
  r.label = LabelFromJson(body.value("label", json()), "label");
  r.sim.record_every = RecordEveryFromJson(body.value("record_every", json()), "record_every");
  r.series_float32 = SeriesFloat32FromJson(body.value("storage", json()), "storage");
  return r;
}

}  // namespace vt
