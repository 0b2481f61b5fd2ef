// Comparisons: several controllers on one scenario. Every controller's
// configuration is validated before the first simulation, so a bad request
// stores nothing; the controllers then run in parallel (the study runner) and
// the runs and the comparison are stored in one transaction (the store), on
// the server's one writer thread.
#include <memory>

#include "server/codec/compare_json.h"
#include "server/http/errors.h"
#include "server/http/request.h"
#include "server/http/routes/routes.h"
#include "server/store/comparison_answer.h"
#include "server/store/spooled_record.h"
#include "server/store/study_storage.h"
#include "server/study/study_runner.h"

namespace vt {

void HandleCompare(ApiContext& ctx, const Request& req, Response& res) {
  CompareRequest request = ParseCompareRequest(ParseJsonObjectBody(req), ctx.scenarios, ctx.step_budget);
  std::vector<StudyJob> jobs;
  for (ControllerConfig& c : request.controllers) jobs.push_back({request.scenario, std::move(c)});

  const MemoryBudget::Lease lease =
      ctx.memory.Admit(jobs.size() * PredictedSimulationBytes(request.scenario, request.sim), "this comparison");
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
  const std::vector<StudyRun> runs = RunStudy(jobs, request.sim);
  for (const StudyRun& r : runs) ctx.metrics.CountSimulation(r.result.metrics.steps, r.result.metrics.wall_ms / 1e3);
  // The writer queue (shared with every other write of the server) writes the
  // runs and the comparison in one transaction, the series from the spools.
  const PreparedStudy prepared =
      PrepareComparison(runs, request.label, request.tags, db::SeriesEncoding::kZstdFloat64, spools);
  StoredStudy stored;
  ctx.db.Write([&](db::Database& writer) { stored = StorePrepared(writer, prepared); }, prepared.bytes);
  db::Database& database = ctx.db.Get();
  res.set_header("Location", "/api/comparisons/" + std::to_string(stored.comparison_id));
  SendJson(res, ComparisonAnswerJson(database, *database.GetComparison(stored.comparison_id)), 201);
}

void HandleGetComparison(ApiContext& ctx, const Request& req, Response& res) {
  const int64_t id = PathId(req, "comparison");
  db::Database& database = ctx.db.Get();
  const auto row = database.GetComparison(id);
  if (!row) throw ApiError(ErrorCode::kNotFound, "no comparison " + std::to_string(id));
  SendJson(res, ComparisonAnswerJson(database, *row));
}

}  // namespace vt
