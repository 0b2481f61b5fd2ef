// Comparisons: several controllers on one scenario. Every controller's
// configuration is validated before the first simulation, so a bad request
// stores nothing; the runs and the comparison are stored in one transaction.
#include <algorithm>
#include <limits>
#include <set>

#include "db/sqlite.h"
#include "engine/config_error.h"
#include "engine/controller_registry.h"
#include "server/http/errors.h"
#include "server/http/routes/routes.h"
#include "server/http/request.h"
#include "server/codec/run_request.h"
#include "server/store/run_storage.h"

namespace vt {
namespace {

constexpr size_t kMaxControllers = 8;

/// The table of a comparison: per run its controller, status and metrics, and
/// its ITAE per axis divided by the best of the compared runs (1 = best).
json ComparisonJson(db::Database& database, const db::ComparisonRow& row) {
  json table = json::array();
  std::array<double, 3> best;
  best.fill(std::numeric_limits<double>::infinity());
  std::vector<db::RunRow> runs;
  for (int64_t id : row.run_ids) {
    if (auto run = database.GetRun(id)) {
      for (int a = 0; a < 3; ++a) best[a] = std::min(best[a], run->itae[a]);
      runs.push_back(std::move(*run));
    }
  }
  json run_ids = json::array();
  for (const db::RunRow& run : runs) {
    json ratio = json::array();
    for (int a = 0; a < 3; ++a) ratio.push_back(best[a] > 0 ? json(run.itae[a] / best[a]) : json());
    table.push_back({{"run_id", run.id},
                     {"controller", run.controller},
                     {"status", run.status},
                     {"itae", run.itae},
                     {"itae_sum", run.itae_sum},
                     {"itae_ratio_to_best", ratio},
                     {"metrics", json::parse(run.metrics_json, nullptr, false)},
                     {"links", {{"run", "/api/runs/" + std::to_string(run.id)}}}});
    run_ids.push_back(run.id);
  }
  json spec = json::parse(row.spec_json, nullptr, false);
  return {{"id", row.id},
          {"created_at", db::FormatTimeMs(row.created_at_ms)},
          {"label", row.label},
          {"scenario", spec.is_object() ? spec.value("scenario", json()) : json()},
          {"run_ids", run_ids},
          {"table", table},
          {"links", {{"self", "/api/comparisons/" + std::to_string(row.id)}}}};
}

}  // namespace

void HandleCompare(ApiContext& ctx, const Request& req, Response& res) {
  const json body = ParseJsonObjectBody(req);
  RequireKnownKeys(body, {"scenario", "controllers", "params", "overrides", "tags", "label", "record_every"});
  const Scenario scenario = ScenarioFromRequest(body, ctx.options.max_steps);

  if (!body.contains("controllers")) throw ConfigError("controllers", "is required (an array of controller names)");
  const json& names = body["controllers"];
  if (!names.is_array() || names.empty() || names.size() > kMaxControllers) {
    throw ConfigError("controllers", "must be an array of 1 to " + std::to_string(kMaxControllers) + " controller names");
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
      MakeController(c);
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
  SimOptions sim;
  sim.record_every = RecordEveryFromJson(body.value("record_every", json()), "record_every");
  const std::vector<std::string> tags = TagsFromJson(body.value("tags", json()), "tags");
  const std::string label = LabelFromJson(body.value("label", json()), "label");

  std::vector<SimResult> results;
  for (const ControllerConfig& c : configs) {
    auto controller = MakeController(c);
    results.push_back(Simulate(scenario, *controller, sim));
    ctx.metrics.CountSimulation(results.back().metrics.steps, results.back().metrics.wall_ms / 1e3);
  }
  // The runs and their comparison are stored together or not at all (the
  // simulations ran before, so the write lock is held only for the writes).
  db::Database& database = ctx.db.Get();
  db::Transaction tx(database.connection());
  std::vector<int64_t> run_ids;
  for (size_t i = 0; i < configs.size(); ++i) {
    run_ids.push_back(StoreSimulation(database, scenario, configs[i], results[i], tags, label));
  }
  json spec = {{"scenario", scenario.name}, {"controllers", names}, {"params", params}};
  const int64_t id = database.InsertComparison(label, spec.dump(), run_ids);
  tx.Commit();
  res.set_header("Location", "/api/comparisons/" + std::to_string(id));
  SendJson(res, ComparisonJson(database, *database.GetComparison(id)), 201);
}

void HandleGetComparison(ApiContext& ctx, const Request& req, Response& res) {
  const int64_t id = PathId(req, "comparison");
  db::Database& database = ctx.db.Get();
  const auto row = database.GetComparison(id);
  if (!row) throw ApiError(ErrorCode::kNotFound, "no comparison " + std::to_string(id));
  SendJson(res, ComparisonJson(database, *row));
}

}  // namespace vt
