// Runs: create (admitted by the memory budget, simulated on the request
// thread under the step budget with the record spooled as it is made, then
// stored with its whole record in one transaction), list, get, series
// (decimated for plots) and CSV streamed from the database, retag, delete.
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "db/errors.h"
#include "db/series_codec.h"
#include "engine/config_error.h"
#include "engine/controller_registry.h"
#include "server/http/errors.h"
#include "server/http/routes/downloads.h"
#include "server/http/routes/routes.h"
#include "server/http/request.h"
#include "server/codec/run_request.h"
#include "server/store/run_storage.h"
#include "server/store/spooled_record.h"

namespace vt {
namespace {

void SendStoredRun(Response& res, db::Database& database, int64_t id, bool include_scenario, int status = 200) {
  const auto row = database.GetRun(id);
  if (!row) throw ApiError(ErrorCode::kNotFound, "no run " + std::to_string(id));
  res.status = status;
  res.set_content(RunApiText(*row, include_scenario), "application/json");
}

// The body moved in rather than copied (set_content copies): a page is ~100 KB.
void SendJsonText(Response& res, std::string&& body) {
  res.body = std::move(body);
  res.set_header("Content-Type", "application/json");
}

// The channels asked for, each once, in the order first named: a name given
// twice is sent once (a list can name at most the run's channels, which the
// stream checks: an unknown one is 422 "channels").
std::vector<std::string> ChannelList(const Request& req) {
  std::vector<std::string> names;
  if (!req.has_param("channels")) return names;
  std::stringstream list(req.get_param_value("channels"));
  std::set<std::string> seen;
  std::string name;
  while (std::getline(list, name, ',')) {
    if (name.empty()) throw ApiError(ErrorCode::kBadRequest, "an empty channel name in the list", "channels");
    if (seen.insert(name).second) names.push_back(name);
  }
  if (names.empty()) throw ApiError(ErrorCode::kBadRequest, "an empty channel list", "channels");
  return names;
}

}  // namespace

void HandleCreateRun(ApiContext& ctx, const Request& req, Response& res) {
  RunRequest run = ParseRunRequest(ParseJsonObjectBody(req), ctx.scenarios, ctx.step_budget);
  auto controller = MakeController(run.controller, run.scenario);
  const MemoryBudget::Lease lease = ctx.memory.Admit(PredictedSimulationBytes(run.scenario, run.sim), "this run");
  // The record is compressed block by block as it is simulated, into a spill
  // file beside the database: the run holds one chunk of samples, and the one
  // writer thread (queued, batched with concurrent POSTs) only copies blocks.
  const db::SeriesEncoding encoding =
      run.series_float32 ? db::SeriesEncoding::kZstdFloat32 : db::SeriesEncoding::kZstdFloat64;
  SpooledRecord spooled(ctx.options.db_path, encoding);
  run.sim.sink = &spooled;
  const SimResult result = Simulate(run.scenario, *controller, run.sim);
  ctx.metrics.CountSimulation(result.metrics.steps, result.metrics.wall_ms / 1e3);
  db::NewRun row = MakeNewRun(run.scenario, run.controller, result, run.tags, run.label);
  row.series_encoding = encoding;
  if (run.sim.record) row.spooled = &spooled.spool();
  int64_t id = 0;
  ctx.db.Write([&](db::Database& writer) { id = writer.InsertRun(row); }, spooled.spool().bytes());
  res.set_header("Location", "/api/runs/" + std::to_string(id));
  SendStoredRun(res, ctx.db.Get(), id, false, 201);
}

void HandleListRuns(ApiContext& ctx, const Request& req, Response& res) {
  const db::RunQuery query = db::RunQuery::FromParams(QueryParams(req));
  // Each item is the run's stored text (db/run_text.h): nothing is parsed or formatted here.
  std::string body = "{\"items\":[";
  body.reserve(static_cast<size_t>(query.limit) * 2048 + 64);  // about a tlc run's item each
  const std::string next_cursor = ctx.db.Get().AppendRunTexts(query, body);
  body += "],\"next_cursor\":";
  body += next_cursor.empty() ? "null" : json(next_cursor).dump();
  body += '}';
  SendJsonText(res, std::move(body));
}

void HandleGetRun(ApiContext& ctx, const Request& req, Response& res) {
  RequireKnownParams(req, {});
  const int64_t id = PathId(req, "run");
  std::optional<std::string> text = ctx.db.Get().GetRunText(id, true);
  if (!text) throw ApiError(ErrorCode::kNotFound, "no run " + std::to_string(id));
  SendJsonText(res, std::move(*text));
}

void HandleGetRunSeries(ApiContext& ctx, const Request& req, Response& res) {
  RequireKnownParams(req, {"channels", "max_points", "t_from", "t_to"});
  const int64_t id = PathId(req, "run");
  const std::vector<std::string> channels = ChannelList(req);
  // Without max_points every sample is returned (nothing is decimated).
  const long max_points = QueryInteger(req, "max_points", 100'000'000, 2, 100'000'000);
  // t_from/t_to: only the samples in that window, decimated within it (a zoomed plot).
  std::optional<db::TimeWindow> window;
  const std::optional<double> from = QueryNumber(req, "t_from"), to = QueryNumber(req, "t_to");
  if (from || to) {
    window = db::TimeWindow{from.value_or(-std::numeric_limits<double>::infinity()),
                            to.value_or(std::numeric_limits<double>::infinity())};
    if (window->t_to < window->t_from) throw ApiError(ErrorCode::kBadRequest, "must be >= t_from", "t_to");
  }
  StreamRunSeries(ctx, id, SeriesQuery{channels, static_cast<size_t>(max_points), window}, res);
}

void HandleGetRunCsv(ApiContext& ctx, const Request& req, Response& res) {
  StreamRunCsv(ctx, PathId(req, "run"), res);
}

void HandleUpdateRun(ApiContext& ctx, const Request& req, Response& res) {
  const int64_t id = PathId(req, "run");
  const json body = ParseJsonObjectBody(req);
  // Only the tags change: everything else of a run is what it ran with.
  RequireKnownKeys(body, {"tags"});
  if (!body.contains("tags")) throw ConfigError("tags", "is required (the run's new list of tags)");
  const std::vector<std::string> tags = TagsFromJson(body["tags"], "tags");
  bool found = false;
  ctx.db.Write([&](db::Database& writer) { found = writer.SetRunTags(id, tags); });
  if (!found) throw ApiError(ErrorCode::kNotFound, "no run " + std::to_string(id));
  SendStoredRun(res, ctx.db.Get(), id, false);
}

void HandleDeleteRun(ApiContext& ctx, const Request& req, Response& res) {
  const int64_t id = PathId(req, "run");
  bool deleted = false;
  // Alone: a delete on a full disk frees the reserve and tries again, in transactions of its own.
  ctx.db.Write([&](db::Database& writer) { deleted = writer.DeleteRun(id); }, 0, /*alone=*/true);
  if (!deleted) throw ApiError(ErrorCode::kNotFound, "no run " + std::to_string(id));
  res.status = 204;
}

}  // namespace vt
