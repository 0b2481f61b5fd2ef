// Scenarios: the built-ins (read-only) and the stored ones (create, read,
// replace, delete), and the JSON Schema every scenario body is checked against.
#include "db/scenario_rows.h"
#include "engine/config_error.h"
#include "engine/scenario.h"
#include "server/codec/scenario_schema.h"
#include "server/http/errors.h"
#include "server/http/request.h"
#include "server/http/routes/routes.h"
#include "server/store/scenario_storage.h"

namespace vt {
namespace {

void RefuseBuiltin(const std::string& name, const std::string& method) {
  if (IsBuiltinScenario(name)) {
    throw ApiError(ErrorCode::kForbidden,
                   "'" + name + "' is a built-in scenario and cannot be changed (" + method +
                       "); store a copy under another name with POST /api/scenarios",
                   "name");
  }
}

json StoredItem(db::Database& database, const std::string& name) {
  const auto row = db::GetScenario(database.connection(), name);
  if (!row) throw ApiError(ErrorCode::kNotFound, "no scenario '" + name + "'", "name");
  return ScenarioItemJson(ScenarioFromJson(json::parse(row->spec_json), ScenarioCatalog(), "scenario"), false, &*row);
}

}  // namespace

void HandleScenarioSchema(ApiContext&, const Request&, Response& res) {
  res.status = 200;
  res.set_content(ScenarioJsonSchema().dump(), "application/schema+json");
}

void HandleListScenarios(ApiContext& ctx, const Request&, Response& res) {
  SendJson(res, {{"items", ListScenarioItems(ctx.db.Get())}});
}

void HandleGetScenario(ApiContext& ctx, const Request& req, Response& res) {
  const std::string name = req.matches[1];
  if (IsBuiltinScenario(name)) {
    SendJson(res, ScenarioItemJson(FindScenario(name), true));
    return;
  }
  SendJson(res, StoredItem(ctx.db.Get(), name));
}

void HandleCreateScenario(ApiContext& ctx, const Request& req, Response& res) {
  const json body = ParseJsonObjectBody(req);
  const Scenario s = StoredScenarioFromBody(body, ctx.scenarios);
  const std::string text = ScenarioToJson(s).dump();
  bool inserted = false;
  ctx.db.Write([&](db::Database& writer) { inserted = db::InsertScenario(writer.connection(), s.name, text); });
  if (!inserted) {
    throw ApiError(ErrorCode::kConflict, "a scenario '" + s.name + "' exists already (PUT replaces it)", "name");
  }
  res.set_header("Location", "/api/scenarios/" + s.name);
  SendJson(res, StoredItem(ctx.db.Get(), s.name), 201);
}

void HandleReplaceScenario(ApiContext& ctx, const Request& req, Response& res) {
  const std::string name = req.matches[1];
  RefuseBuiltin(name, "PUT");
  const json body = ParseJsonObjectBody(req);
  db::Database& database = ctx.db.Get();
  if (!db::GetScenario(database.connection(), name)) {
    throw ApiError(ErrorCode::kNotFound, "no scenario '" + name + "' (POST /api/scenarios creates one)", "name");
  }
  const Scenario s = StoredScenarioFromBody(body, ctx.scenarios, name);
  const std::string text = ScenarioToJson(s).dump();
  bool updated = false;
  ctx.db.Write([&](db::Database& writer) { updated = db::UpdateScenario(writer.connection(), name, text); });
  if (!updated) {
    throw ApiError(ErrorCode::kNotFound, "no scenario '" + name + "'", "name");
  }
  SendJson(res, StoredItem(database, name));
}

void HandleDeleteScenario(ApiContext& ctx, const Request& req, Response& res) {
  const std::string name = req.matches[1];
  RefuseBuiltin(name, "DELETE");
  bool deleted = false;
  ctx.db.Write([&](db::Database& writer) { deleted = db::DeleteScenario(writer.connection(), name); });
  if (!deleted) {
    throw ApiError(ErrorCode::kNotFound, "no scenario '" + name + "'", "name");
  }
  res.status = 204;
}

}  // namespace vt
