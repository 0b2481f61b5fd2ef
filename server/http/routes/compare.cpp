// Comparisons: several controllers on one scenario. Every controller's
// configuration is validated before the first simulation, so a bad request
// stores nothing; the controllers then run in parallel (the study runner) and
// the runs and the comparison are stored in one transaction (the store), on
// the server's one writer thread.
#include <memory>
#include <set>

#include "engine/config_error.h"
#include "engine/controller_registry.h"
#include "server/codec/run_request.h"
#include "server/http/errors.h"
#include "server/http/request.h"
#include "server/http/routes/routes.h"
#include "server/store/spooled_record.h"
#include "server/store/study_storage.h"
#include "server/study/comparison.h"
#include "server/study/study_runner.h"

namespace vt {
namespace {

constexpr size_t kMaxControllers = 8;

/// The table of a comparison: per run its controller, status and metrics, and
/// its ratio to the best of the compared runs per metric (1 = best; the
/// study's ratios, so the CLI's `compare` and the API agree).
json ComparisonJson(db::Database& database, const db::ComparisonRow& row) {
  std::vector<db::RunRow> runs;
  std::vector<Metrics> metrics;
  for (int64_t id : row.run_ids) {
    if (auto run = database.GetRun(id)) {
      metrics.push_back(MetricsFromJson(json::parse(run->metrics_json)));
      runs.push_back(std::move(*run));
    }
  }
  const std::vector<json> ratios = RatiosToBestJson(metrics);
  json table = json::array(), run_ids = json::array();
  for (size_t i = 0; i < runs.size(); ++i) {
    const db::RunRow& run = runs[i];
    table.push_back({{"run_id", run.id},
                     {"controller", run.controller},
                     {"status", run.status},
                     {"itae", run.itae},
                     {"itae_sum", run.itae_sum},
                     {"itae_ratio_to_best", ratios[i]["itae"]},
                     {"ratio_to_best", ratios[i]},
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

/// The controllers of the body, each validated (a field naming the entry that is wrong).
std::vector<ControllerConfig> ControllersFromBody(const json& body, const Scenario& scenario) {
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

void HandleCompare(ApiContext& ctx, const Request& req, Response& res) {
  const json body = ParseJsonObjectBody(req);
  RequireKnownKeys(body, {"scenario", "controllers", "params", "overrides", "tags", "label", "record_every"});
  const Scenario scenario = ScenarioFromRequest(body, ctx.options.max_steps);
  std::vector<StudyJob> jobs;
  for (ControllerConfig& c : ControllersFromBody(body, scenario)) jobs.push_back({scenario, std::move(c)});
  SimOptions sim;
  sim.record_every = RecordEveryFromJson(body.value("record_every", json()), "record_every");
  const std::vector<std::string> tags = TagsFromJson(body.value("tags", json()), "tags");
  const std::string label = LabelFromJson(body.value("label", json()), "label");

  const MemoryBudget::Lease lease =
      ctx.memory.Admit(jobs.size() * PredictedSimulationBytes(scenario, sim), "this comparison");
  // Every run's record is compressed block by block as it is simulated, into
  // a spill file of its own: a run holds one chunk of samples, not its length.
  std::vector<std::unique_ptr<SpooledRecord>> records;
  std::vector<const db::SeriesSpool*> spools;
  for (StudyJob& job : jobs) {
    records.push_back(std::make_unique<SpooledRecord>(ctx.options.db_path, db::SeriesEncoding::kZstdFloat64));
    job.sink = records.back().get();
    spools.push_back(&records.back()->spool());
  }
  // On this thread and at most one more per core (never more than the
  // controllers): the request's own bounded parallel map, not the job pool,
  // whose workers belong to tuning jobs that run for minutes.
  const std::vector<StudyRun> runs = RunStudy(jobs, sim);
  for (const StudyRun& r : runs) ctx.metrics.CountSimulation(r.result.metrics.steps, r.result.metrics.wall_ms / 1e3);
  // The writer queue (shared with every other write of the server) writes the
  // runs and the comparison in one transaction, the series from the spools.
  const PreparedStudy prepared = PrepareComparison(runs, label, tags, db::SeriesEncoding::kZstdFloat64, spools);
  StoredStudy stored;
  ctx.db.Write([&](db::Database& writer) { stored = StorePrepared(writer, prepared); }, prepared.bytes);
  db::Database& database = ctx.db.Get();
  res.set_header("Location", "/api/comparisons/" + std::to_string(stored.comparison_id));
  SendJson(res, ComparisonJson(database, *database.GetComparison(stored.comparison_id)), 201);
}

void HandleGetComparison(ApiContext& ctx, const Request& req, Response& res) {
  const int64_t id = PathId(req, "comparison");
  db::Database& database = ctx.db.Get();
  const auto row = database.GetComparison(id);
  if (!row) throw ApiError(ErrorCode::kNotFound, "no comparison " + std::to_string(id));
  SendJson(res, ComparisonJson(database, *row));
}

}  // namespace vt
