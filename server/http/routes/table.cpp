#include "server/http/routes/routes.h"

namespace vt {

RouteTable ApiRoutes() {
  // Matching order: the .csv route before the plain id route.
  return {
      {
          // method   pattern                          regex                                      handler
          {"GET",    "/api/health",                    R"(/api/health)",                          HandleHealth},
          {"GET",    "/metrics",                       R"(/metrics)",                             HandleMetrics},
          {"GET",    "/api/openapi.yaml",              R"(/api/openapi\.yaml)",                   HandleOpenApi},
          {"GET",    "/api/scenarios",                 R"(/api/scenarios)",                       HandleListScenarios},
          {"GET",    "/api/scenarios/{name}",          R"(/api/scenarios/([^/]+))",               HandleGetScenario},
          {"GET",    "/api/controllers",               R"(/api/controllers)",                     HandleListControllers},
          {"GET",    "/api/controllers/{name}",        R"(/api/controllers/([^/]+))",             HandleGetController},
          {"POST",   "/api/runs",                      R"(/api/runs)",                            HandleCreateRun},
          {"GET",    "/api/runs",                      R"(/api/runs)",                            HandleListRuns},
          {"GET",    "/api/runs/{id}.csv",             R"(/api/runs/([^/]+)\.csv)",               HandleGetRunCsv},
          {"GET",    "/api/runs/{id}/series",          R"(/api/runs/([^/]+)/series)",             HandleGetRunSeries},
          {"GET",    "/api/runs/{id}",                 R"(/api/runs/([^/]+))",                    HandleGetRun},
          {"PATCH",  "/api/runs/{id}",                 R"(/api/runs/([^/]+))",                    HandleUpdateRun},
          {"DELETE", "/api/runs/{id}",                 R"(/api/runs/([^/]+))",                    HandleDeleteRun},
          {"POST",   "/api/compare",                   R"(/api/compare)",                         HandleCompare},
          {"GET",    "/api/comparisons/{id}",          R"(/api/comparisons/([^/]+))",             HandleGetComparison},
          {"POST",   "/api/tunings",                   R"(/api/tunings)",                         HandleCreateTuning},
          {"GET",    "/api/tunings",                   R"(/api/tunings)",                         HandleListTunings},
          {"GET",    "/api/tunings/{id}",              R"(/api/tunings/([^/]+))",                 HandleGetTuning},
          {"GET",    "/api/tunings/{id}/evaluations",  R"(/api/tunings/([^/]+)/evaluations)",     HandleListEvaluations},
          {"GET",    "/api/tunings/{id}/events",       R"(/api/tunings/([^/]+)/events)",          HandleTuningEvents},
          {"POST",   "/api/tunings/{id}/cancel",       R"(/api/tunings/([^/]+)/cancel)",          HandleCancelTuning},
          {"POST",   "/api/tunings/{id}/resume",       R"(/api/tunings/([^/]+)/resume)",          HandleResumeTuning},
          {"GET",    "/api/tunings/{id}/ensembles/{k}/samples/{i}",
                     R"(/api/tunings/([^/]+)/ensembles/([^/]+)/samples/([^/]+))",                   HandleGetEnsembleSample},
      },
      {"GET", "static", R"(/.*)", HandleStatic},
  };
}

}  // namespace vt
