#include "server/codec/compare_json.h"

#include <set>

#include "engine/config_error.h"
#include "engine/controller_registry.h"
#include "server/codec/run_request.h"

namespace vt {
namespace {

/// The controllers of the body, each validated (a field naming the entry that is wrong).
std::vector<ControllerConfig> ControllersFromBody(const json& body, const Scenario& scenario) {
  if (!body.contains("controllers")) throw ConfigError("controllers", "is required (an array of controller names)");
  const json& names = body["controllers"];
  if (!names.is_array() || names.empty() || names.size() > kMaxComparedControllers) {
    throw ConfigError("controllers",
                      "must be an array of 1 to " + std::to_string(kMaxComparedControllers) + " controller names");
  }
  const json params = body.value("params", json::object());
  if (!params.is_object()) throw ConfigError("params", std::string("must be an object keyed by controller, got ") + params.type_name());

  std::vector<ControllerConfig> configs;
  std::set<std::string> seen;
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string f = "controllers[" + std::to_string(i) + "]";
    if (!names[i].is_string()) throw ConfigError(f, std::string("must be a string, got ") + names[i].type_name());
    ControllerConfig c;
    c.name = names[i].get<std::string>();
    if (!seen.insert(c.name).second) throw ConfigError(f, "'" + c.name + "' is listed twice");
    try {
      FindController(c.name);
    } catch (const ConfigError& e) {
      throw ConfigError(f, e.message());
    }
    c.params = ParamsFromJson(params.value(c.name, json()), "params." + c.name);
    try {
      MakeController(c, scenario);
    } catch (const ConfigError& e) {
      // "params.kp" from the registry becomes "params.pid.kp": the field as written.
      const std::string field = e.field().rfind("params.", 0) == 0 ? "params." + c.name + e.field().substr(6) : e.field();
      throw ConfigError(field, e.message());
    }
    configs.push_back(std::move(c));
  }
  for (const auto& [key, value] : params.items()) {
    if (!seen.count(key)) throw ConfigError("params." + key, "is not one of the compared controllers");
  }
  return configs;
}

}  // namespace

CompareRequest ParseCompareRequest(const json& body, const ScenarioCatalog& catalog, const StepBudget& budget) {
  RequireKnownKeys(body, {"scenario", "controllers", "params", "overrides", "tags", "label", "record_every"});
  CompareRequest r;
  r.scenario = ScenarioFromRequest(body, catalog, budget);
  r.controllers = ControllersFromBody(body, r.scenario);
  r.sim.record_every = RecordEveryFromJson(body.value("record_every", json()), "record_every");
  r.tags = TagsFromJson(body.value("tags", json()), "tags");
  r.label = LabelFromJson(body.value("label", json()), "label");
  return r;
}

json ComparisonJson(int64_t id, const std::string& created_at, const std::string& label, const std::string& spec_json,
                    const std::vector<ComparedRun>& runs) {
  json table = json::array(), run_ids = json::array();
  for (const ComparedRun& run : runs) {
    json ratio = run.ratio_to_best;  // a missing metric reads as null, as it always did
    table.push_back({{"run_id", run.id},
                     {"controller", run.controller},
                     {"status", run.status},
                     {"itae", run.itae},
                     {"itae_sum", run.itae_sum},
                     {"itae_ratio_to_best", ratio["itae"]},
                     {"ratio_to_best", run.ratio_to_best},
                     {"metrics", json::parse(run.metrics_json, nullptr, false)},
                     {"links", {{"run", "/api/runs/" + std::to_string(run.id)}}}});
    run_ids.push_back(run.id);
  }
  const json spec = json::parse(spec_json, nullptr, false);
  return {{"id", id},
          {"created_at", created_at},
          {"label", label},
          {"scenario", spec.is_object() ? spec.value("scenario", json()) : json()},
          {"run_ids", run_ids},
          {"table", table},
          {"links", {{"self", "/api/comparisons/" + std::to_string(id)}}}};
}

}  // namespace vt
