#pragma once
/// Every route handler, by resource. They may throw ApiError, ConfigError or
/// db::FieldError: the route wrapper in http_server.cpp maps each to its
/// status and error body, so a handler never has to.
#include "http_lib.h"

#include "http_context.h"

namespace vt {

using Request = httplib::Request;
using Response = httplib::Response;

// http_catalog.cpp (also the static files, last in the table)
void HandleHealth(ApiContext& ctx, const Request& req, Response& res);
void HandleMetrics(ApiContext& ctx, const Request& req, Response& res);
void HandleOpenApi(ApiContext& ctx, const Request& req, Response& res);
void HandleListScenarios(ApiContext& ctx, const Request& req, Response& res);
void HandleGetScenario(ApiContext& ctx, const Request& req, Response& res);
void HandleListControllers(ApiContext& ctx, const Request& req, Response& res);
void HandleGetController(ApiContext& ctx, const Request& req, Response& res);
void HandleStatic(ApiContext& ctx, const Request& req, Response& res);

// http_runs.cpp
void HandleCreateRun(ApiContext& ctx, const Request& req, Response& res);
void HandleListRuns(ApiContext& ctx, const Request& req, Response& res);
void HandleGetRun(ApiContext& ctx, const Request& req, Response& res);
void HandleGetRunSeries(ApiContext& ctx, const Request& req, Response& res);
void HandleGetRunCsv(ApiContext& ctx, const Request& req, Response& res);
void HandleUpdateRun(ApiContext& ctx, const Request& req, Response& res);
void HandleDeleteRun(ApiContext& ctx, const Request& req, Response& res);

// http_compare.cpp
void HandleCompare(ApiContext& ctx, const Request& req, Response& res);
void HandleGetComparison(ApiContext& ctx, const Request& req, Response& res);

// http_tunings.cpp
void HandleCreateTuning(ApiContext& ctx, const Request& req, Response& res);
void HandleListTunings(ApiContext& ctx, const Request& req, Response& res);
void HandleGetTuning(ApiContext& ctx, const Request& req, Response& res);
void HandleListEvaluations(ApiContext& ctx, const Request& req, Response& res);
void HandleTuningEvents(ApiContext& ctx, const Request& req, Response& res);
void HandleCancelTuning(ApiContext& ctx, const Request& req, Response& res);
void HandleResumeTuning(ApiContext& ctx, const Request& req, Response& res);


}  // namespace vt
