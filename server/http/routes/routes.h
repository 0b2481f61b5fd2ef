#pragma once
/// Every route handler, by resource, and the API's route table. Handlers may
/// throw ApiError, ConfigError, JobError or db::FieldError: the route wrapper
/// in server/http/server.cpp maps each to its status and error body, so a
/// handler never has to.
#include "server/http/context.h"
#include "server/http/route.h"

namespace vt {

/// Every route of the API in matching order, the static files last.
RouteTable ApiRoutes();

// service.cpp (the static files are the table's fallback)
void HandleHealth(ApiContext& ctx, const Request& req, Response& res);
void HandleMetrics(ApiContext& ctx, const Request& req, Response& res);
void HandleOpenApi(ApiContext& ctx, const Request& req, Response& res);
void HandleStatic(ApiContext& ctx, const Request& req, Response& res);

// scenarios.cpp
void HandleListScenarios(ApiContext& ctx, const Request& req, Response& res);
void HandleGetScenario(ApiContext& ctx, const Request& req, Response& res);

// catalog.cpp
void HandleListControllers(ApiContext& ctx, const Request& req, Response& res);
void HandleGetController(ApiContext& ctx, const Request& req, Response& res);

// runs.cpp
void HandleCreateRun(ApiContext& ctx, const Request& req, Response& res);
void HandleListRuns(ApiContext& ctx, const Request& req, Response& res);
void HandleGetRun(ApiContext& ctx, const Request& req, Response& res);
void HandleGetRunSeries(ApiContext& ctx, const Request& req, Response& res);
void HandleGetRunCsv(ApiContext& ctx, const Request& req, Response& res);
void HandleUpdateRun(ApiContext& ctx, const Request& req, Response& res);
void HandleDeleteRun(ApiContext& ctx, const Request& req, Response& res);

// compare.cpp
void HandleCompare(ApiContext& ctx, const Request& req, Response& res);
void HandleGetComparison(ApiContext& ctx, const Request& req, Response& res);

// tunings.cpp
void HandleCreateTuning(ApiContext& ctx, const Request& req, Response& res);
void HandleListTunings(ApiContext& ctx, const Request& req, Response& res);
void HandleGetTuning(ApiContext& ctx, const Request& req, Response& res);
void HandleListEvaluations(ApiContext& ctx, const Request& req, Response& res);
void HandleTuningEvents(ApiContext& ctx, const Request& req, Response& res);
void HandleCancelTuning(ApiContext& ctx, const Request& req, Response& res);
void HandleResumeTuning(ApiContext& ctx, const Request& req, Response& res);
void HandleGetEnsembleSample(ApiContext& ctx, const Request& req, Response& res);

}  // namespace vt
