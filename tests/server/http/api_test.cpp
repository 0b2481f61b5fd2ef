// Every endpoint's happy path over a loopback socket, with the JSON shape asserted.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <thread>

#include "db/database.h"
#include "engine/controller_registry.h"
#include "engine/scenario.h"
#include "server/codec/tuning_json.h"
#include "server/store/run_storage.h"
#include "test_server.h"

namespace vt::testing {
namespace {

constexpr const char* kJson = "application/json";

json Body(const httplib::Result& r) {
  EXPECT_TRUE(r) << "no response";
  return r ? ParseJson(r->body) : json();
}

/// A short pid run on `calm` (10 s = 1,001 samples) so each test stays fast.
json ShortRun(const std::string& controller = "pid") {
  return {{"scenario", "calm"}, {"controller", controller}, {"overrides", {{"T", 10.0}}}, {"tags", {"api-test"}}};
}

void ExpectFiniteAxis(const json& a) {
  ASSERT_TRUE(a.is_array());
  ASSERT_EQ(a.size(), 3u);
  for (const json& v : a) EXPECT_TRUE(v.is_number() && std::isfinite(v.get<double>())) << a;
}

void ExpectRunShape(const json& run) {
  EXPECT_TRUE(run["id"].is_number_integer());
  EXPECT_TRUE(run["created_at"].is_string());
  EXPECT_EQ(run["scenario"], "calm");
  EXPECT_TRUE(run["controller"].is_string());
  EXPECT_TRUE(run["params"].is_object());
  ExpectFiniteAxis(run["metrics"]["itae"]);
  ExpectFiniteAxis(run["metrics"]["iae"]);
  EXPECT_TRUE(run["metrics"]["itae_sum"].is_number());
  EXPECT_EQ(run["status"], "done");
  EXPECT_EQ(run["samples"], 1001);
  EXPECT_TRUE(run["engine_version"].is_string());
  const std::string self = "/api/runs/" + std::to_string(run["id"].get<long>());
  EXPECT_EQ(run["links"]["self"], self);
  EXPECT_EQ(run["links"]["series"], self + "/series");
  EXPECT_EQ(run["links"]["csv"], self + ".csv");
}

TEST(Api, HealthSaysOkWithVersionAndDatabase) {
  TestServer server;
  auto r = server.Client()->Get("/api/health");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  const json body = Body(r);
  EXPECT_EQ(body["status"], "ok");
  EXPECT_EQ(body["db"], "ok");
  EXPECT_TRUE(body["version"].is_string() && !body["version"].get<std::string>().empty());
  EXPECT_EQ(body["schema_version"], db::kSchemaVersion);
}

TEST(Api, BrowsersGetGzipNotQuality11Brotli) {
  TestServer server;
  auto client = server.Client();
  client->set_decompress(false);
  auto r = client->Get("/api/scenarios", {{"Accept-Encoding", "gzip, deflate, br"}});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->get_header_value("Content-Encoding"), "gzip");
  auto only_br = client->Get("/api/scenarios", {{"Accept-Encoding", "br"}});
  ASSERT_TRUE(only_br);
  EXPECT_EQ(only_br->get_header_value("Content-Encoding"), "");
  EXPECT_EQ(ParseJson(only_br->body)["items"].size(), ScenarioNames().size());
}

TEST(Api, ScenariosListAndOne) {
  TestServer server;
  auto client = server.Client();
  const json list = Body(client->Get("/api/scenarios"));
  ASSERT_TRUE(list["items"].is_array());
  std::vector<std::string> names;
  for (const json& s : list["items"]) names.push_back(s["name"]);
  EXPECT_NE(std::find(names.begin(), names.end(), "paper-case1"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "paper-case2"), names.end());
  const json one = Body(client->Get("/api/scenarios/paper-case2"));
  EXPECT_EQ(one["name"], "paper-case2");
  EXPECT_EQ(one["T"], 300.0);
  ExpectFiniteAxis(one["theta"]);
  EXPECT_TRUE(one["vessel"]["m11"].is_number());
}

TEST(Api, ControllersListAndSchema) {
  TestServer server;
  auto client = server.Client();
  const json list = Body(client->Get("/api/controllers"));
  ASSERT_FALSE(list["items"].empty());
  const json pid = Body(client->Get("/api/controllers/pid"));
  EXPECT_EQ(pid["name"], "pid");
  ASSERT_FALSE(pid["params"].empty());
  for (const json& p : pid["params"]) {
    for (const char* key : {"name", "unit", "doc"}) EXPECT_TRUE(p[key].is_string()) << key << p;
    for (const char* key : {"default", "min", "max"}) EXPECT_TRUE(p[key].is_number()) << key << p;
    EXPECT_TRUE(p["tunable"].is_boolean());
    EXPECT_LE(p["min"].get<double>(), p["default"].get<double>());
    EXPECT_LE(p["default"].get<double>(), p["max"].get<double>());
  }
}

TEST(Api, CreateRunReturns201WithTheStoredRun) {
  TestServer server;
  auto client = server.Client();
  auto r = client->Post("/api/runs", ShortRun().dump(), kJson);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 201) << r->body;
  const json run = Body(r);
  ExpectRunShape(run);
  EXPECT_EQ(r->get_header_value("Location"), run["links"]["self"]);
  EXPECT_EQ(run["tags"], json::array({"api-test"}));

  // The same run read back, now with its scenario object.
  const json again = Body(client->Get(run["links"]["self"].get<std::string>().c_str()));
  ExpectRunShape(again);
  EXPECT_EQ(again["metrics"], run["metrics"]);
  EXPECT_EQ(again["scenario_spec"]["T"], 10.0);
}

// A run on another vessel uses the defaults derived for that vessel (its model's
// masses, its length's time scale), as the engine's default-gain rule says, not
// CyberShip II's; and gains within that vessel's bounds are accepted.
TEST(Api, ARunOnAnotherVesselUsesTheDefaultsDerivedForIt) {
  TestServer server;
  auto client = server.Client();
  const Scenario otter = FindScenario("otter-lemniscate");
  const ParamValues derived = ResolveParams(ControllerConfig{"pid", {}, {}}, otter);
  const ParamValues study = ParamValues::Resolve(FindController("pid").schema, {});
  ASSERT_NE(derived.Get("kd_1"), study.Get("kd_1"));

  const json body = {{"scenario", "otter-lemniscate"}, {"controller", "pid"}, {"overrides", {{"T", 5.0}}}};
  auto r = client->Post("/api/runs", body.dump(), kJson);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 201) << r->body;
  const json run = Body(r);
  EXPECT_DOUBLE_EQ(run["params"]["kd_1"].get<double>(), derived.Get("kd_1"));
  EXPECT_DOUBLE_EQ(run["params"]["kp_2"].get<double>(), derived.Get("kp_2"));

  // The same run compared: the table's pid is the derived one too.
  const json cmp_body = {{"scenario", "otter-lemniscate"}, {"controllers", {"pid"}}, {"overrides", {{"T", 5.0}}}};
  auto c = client->Post("/api/compare", cmp_body.dump(), kJson);
  ASSERT_TRUE(c);
  ASSERT_EQ(c->status, 201) << c->body;
  EXPECT_EQ(Body(c)["table"][0]["metrics"]["itae"], run["metrics"]["itae"]);
}

TEST(Api, ListRunsFiltersSortsAndPaginates) {
  TestServer server;
  auto client = server.Client();
  for (int i = 0; i < 3; ++i) ASSERT_EQ(client->Post("/api/runs", ShortRun().dump(), kJson)->status, 201);
  ASSERT_EQ(client->Post("/api/runs", ShortRun("open_loop").dump(), kJson)->status, 201);

  const json pids = Body(client->Get("/api/runs?controller=pid&sort=itae_sum&limit=2"));
  ASSERT_EQ(pids["items"].size(), 2u);
  for (const json& run : pids["items"]) {
    ExpectRunShape(run);
    EXPECT_EQ(run["controller"], "pid");
  }
  ASSERT_TRUE(pids["next_cursor"].is_string());
  const json rest =
      Body(client->Get(("/api/runs?controller=pid&sort=itae_sum&limit=2&cursor=" + pids["next_cursor"].get<std::string>()).c_str()));
  ASSERT_EQ(rest["items"].size(), 1u);
  EXPECT_TRUE(rest["next_cursor"].is_null());
  EXPECT_EQ(Body(client->Get("/api/runs?tag=api-test"))["items"].size(), 4u);
  EXPECT_EQ(Body(client->Get("/api/runs?tag=other"))["items"].size(), 0u);
}

// The reads send each run's stored text (db/run_text.h): byte for byte the
// stored row formatted, also after new tags and after another program changed
// a row behind the server's back (then it is formatted when read).
TEST(Api, RunReadsAreTheStoredRowFormattedByteForByte) {
  TestServer server;
  auto client = server.Client();
  std::vector<long> ids;
  for (int i = 0; i < 3; ++i) ids.push_back(Body(client->Post("/api/runs", ShortRun().dump(), kJson))["id"].get<long>());
  ASSERT_EQ(client->Patch(("/api/runs/" + std::to_string(ids[1])).c_str(), R"({"tags":["z","a"]})", kJson)->status, 200);
  {
    db::Connection other(server.db_path(), 1000);
    other.Exec("UPDATE runs SET label = 'edited by hand' WHERE id = " + std::to_string(ids[2]));
  }
  db::Database& database = server.context().db.Get();
  std::string items;
  for (long id : {ids[2], ids[1], ids[0]}) {  // newest first
    const auto row = database.GetRun(id);
    ASSERT_TRUE(row);
    auto r = client->Get(("/api/runs/" + std::to_string(id)).c_str());
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 200);
    EXPECT_EQ(r->get_header_value("Content-Type"), kJson);
    EXPECT_EQ(r->body, RunApiText(*row, true)) << id;
    items += (items.empty() ? "" : ",") + RunApiText(*row, false);
  }
  auto list = client->Get("/api/runs?limit=50");
  ASSERT_TRUE(list);
  EXPECT_EQ(list->get_header_value("Content-Type"), kJson);
  EXPECT_EQ(list->body, "{\"items\":[" + items + "],\"next_cursor\":null}");
  EXPECT_EQ(Body(client->Get(("/api/runs/" + std::to_string(ids[2])).c_str()))["label"], "edited by hand");
  EXPECT_EQ(Body(client->Get(("/api/runs/" + std::to_string(ids[1])).c_str()))["tags"], json::array({"a", "z"}));
  EXPECT_EQ(client->Get("/api/runs/99999")->status, 404);
}

TEST(Api, SeriesIsDecimatedPerChannelWithTime) {
  TestServer server;
  auto client = server.Client();
  const json run = Body(client->Post("/api/runs", ShortRun().dump(), kJson));
  const std::string series = run["links"]["series"];

  const json some = Body(client->Get((series + "?channels=x,y,tau1&max_points=100").c_str()));
  EXPECT_EQ(some["run_id"], run["id"]);
  EXPECT_EQ(some["source_samples"], 1001);
  EXPECT_EQ(some["decimated"], true);
  ASSERT_EQ(some["channels"].size(), 3u);
  EXPECT_EQ(some["channels"][0]["name"], "x");
  EXPECT_EQ(some["channels"][2]["name"], "tau1");
  for (const json& ch : some["channels"]) {
    ASSERT_EQ(ch["t"].size(), ch["values"].size());
    EXPECT_LE(ch["t"].size(), 100u);
    EXPECT_EQ(ch["t"].front(), 0.0);
    EXPECT_DOUBLE_EQ(ch["t"].back().get<double>(), 10.0);
    for (size_t i = 1; i < ch["t"].size(); ++i) EXPECT_LT(ch["t"][i - 1].get<double>(), ch["t"][i].get<double>());
  }

  const json all = Body(client->Get(series.c_str()));
  EXPECT_EQ(all["decimated"], false);
  EXPECT_GE(all["channels"].size(), 40u);
  for (const json& ch : all["channels"]) EXPECT_EQ(ch["values"].size(), 1001u) << ch["name"];
}

TEST(Api, CsvHasTheHeaderAndEverySample) {
  TestServer server;
  auto client = server.Client();
  const json run = Body(client->Post("/api/runs", ShortRun().dump(), kJson));
  auto r = client->Get(run["links"]["csv"].get<std::string>().c_str());
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->get_header_value("Content-Type").rfind("text/csv", 0), 0u);
  EXPECT_NE(r->get_header_value("Content-Disposition").find("run-"), std::string::npos);
  EXPECT_EQ(r->body.rfind("t,x,y,psi,", 0), 0u);
  EXPECT_EQ(std::count(r->body.begin(), r->body.end(), '\n'), 1 + 1001);
}

TEST(Api, PatchReplacesTheTagsOnly) {
  TestServer server;
  auto client = server.Client();
  const json run = Body(client->Post("/api/runs", ShortRun().dump(), kJson));
  const std::string self = run["links"]["self"];
  auto r = client->Patch(self.c_str(), R"({"tags":["keep","best"]})", kJson);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const json patched = Body(r);
  EXPECT_EQ(patched["tags"], json::array({"best", "keep"}));
  EXPECT_EQ(patched["metrics"], run["metrics"]);
  EXPECT_EQ(Body(client->Get("/api/runs?tag=keep"))["items"].size(), 1u);
  EXPECT_EQ(Body(client->Get("/api/runs?tag=api-test"))["items"].size(), 0u);
}

TEST(Api, DeleteRemovesTheRunAndItsSeries) {
  TestServer server;
  auto client = server.Client();
  const json run = Body(client->Post("/api/runs", ShortRun().dump(), kJson));
  const std::string self = run["links"]["self"];
  auto r = client->Delete(self.c_str());
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 204);
  EXPECT_EQ(client->Get(self.c_str())->status, 404);
  EXPECT_EQ(client->Get((self + "/series").c_str())->status, 404);
  EXPECT_EQ(client->Delete(self.c_str())->status, 404);
}

TEST(Api, CompareStoresEveryRunAndTheTable) {
  TestServer server;
  auto client = server.Client();
  const json request = {{"scenario", "calm"},
                        {"overrides", {{"T", 10.0}}},
                        {"controllers", {"pid", "open_loop"}},
                        {"params", {{"pid", {{"kp_1", 30.0}}}}}};
  auto r = client->Post("/api/compare", request.dump(), kJson);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 201) << r->body;
  const json cmp = Body(r);
  ASSERT_EQ(cmp["run_ids"].size(), 2u);
  ASSERT_EQ(cmp["table"].size(), 2u);
  EXPECT_EQ(cmp["table"][0]["controller"], "pid");
  EXPECT_EQ(cmp["table"][1]["controller"], "open_loop");
  for (int axis = 0; axis < 3; ++axis) {
    const double a = cmp["table"][0]["itae_ratio_to_best"][axis];
    const double b = cmp["table"][1]["itae_ratio_to_best"][axis];
    EXPECT_DOUBLE_EQ(std::min(a, b), 1.0);
  }
  for (const json& id : cmp["run_ids"]) EXPECT_EQ(client->Get(("/api/runs/" + id.dump()).c_str())->status, 200);
  EXPECT_EQ(Body(client->Get(cmp["links"]["self"].get<std::string>().c_str()))["run_ids"], cmp["run_ids"]);
}

TEST(Api, CompareTableHasTheStudysRatiosForEveryMetric) {
  TestServer server;
  auto client = server.Client();
  const json request = {{"scenario", "calm"}, {"overrides", {{"T", 5.0}}}, {"controllers", {"pid", "backstepping"}}};
  auto r = client->Post("/api/compare", request.dump(), kJson);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 201) << r->body;
  const json cmp = Body(r);
  EXPECT_EQ(cmp["scenario"], "calm");
  double best_sum = std::numeric_limits<double>::infinity();
  for (const json& row : cmp["table"]) best_sum = std::min(best_sum, row["itae_sum"].get<double>());
  for (const json& row : cmp["table"]) {
    EXPECT_EQ(row["ratio_to_best"]["itae"], row["itae_ratio_to_best"]);
    for (const char* key : {"iae", "max_error_after_settle", "control_energy", "saturated_fraction"}) {
      EXPECT_EQ(row["ratio_to_best"][key].size(), 3u) << key;
    }
    EXPECT_DOUBLE_EQ(row["ratio_to_best"]["itae_sum"].get<double>(), row["itae_sum"].get<double>() / best_sum);
  }
  // Read back, the stored comparison answers the same table.
  EXPECT_EQ(Body(client->Get(cmp["links"]["self"].get<std::string>().c_str()))["table"], cmp["table"]);
}

/// Counts the rows a compare writes, straight from the file.
int64_t StoredRows(const std::string& db_path) {
  db::Database database(db_path);
  int64_t n = 0;
  for (const char* table : {"runs", "run_tags", "run_series", "comparisons", "comparison_runs"}) {
    n += database.connection().QueryInt(std::string("SELECT count(*) FROM ") + table);
  }
  return n;
}

TEST(Api, ACompareThatFailsHalfwayStoresNothing) {
  TestServer server;
  auto client = server.Client();
  const json request = {{"scenario", "calm"},
                        {"overrides", {{"T", 5.0}}},
                        {"controllers", {"pid", "backstepping", "adsmc"}},
                        {"tags", {"half"}}};
  // Faults planted in the file, as a full disk would hit: the second run's
  // insert (the first one is already written), then the comparison row.
  for (const char* trigger :
       {"CREATE TRIGGER fault BEFORE INSERT ON runs WHEN (SELECT count(*) FROM runs) >= 1 "
        "BEGIN SELECT RAISE(ABORT, 'injected fault'); END",
        "CREATE TRIGGER fault BEFORE INSERT ON comparisons BEGIN SELECT RAISE(ABORT, 'injected fault'); END"}) {
    {
      db::Database database(server.db_path());
      database.connection().Exec(trigger);
    }
    auto r = client->Post("/api/compare", request.dump(), kJson);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 503) << r->body;
    EXPECT_EQ(Body(r)["error"]["code"], "unavailable");
    EXPECT_EQ(StoredRows(server.db_path()), 0) << trigger;
    EXPECT_EQ(Body(client->Get("/api/runs"))["items"].size(), 0u);
    db::Database database(server.db_path());
    database.connection().Exec("DROP TRIGGER fault");
  }
  // Without the fault the same request stores its three runs and the comparison.
  auto ok = client->Post("/api/compare", request.dump(), kJson);
  ASSERT_TRUE(ok);
  ASSERT_EQ(ok->status, 201) << ok->body;
  EXPECT_EQ(Body(ok)["run_ids"].size(), 3u);
  EXPECT_EQ(Body(client->Get("/api/runs"))["items"].size(), 3u);
}

TEST(Api, MetricsCountRequestsByRouteAndStoredRuns) {
  TestServer server;
  auto client = server.Client();
  ASSERT_EQ(client->Post("/api/runs", ShortRun().dump(), kJson)->status, 201);
  ASSERT_EQ(client->Get("/api/runs/1")->status, 200);
  ASSERT_EQ(client->Get("/api/runs/999")->status, 404);
  // The count is taken after the response is written, so it can trail the
  // client by a moment: read until the last request shows (or a minute passes).
  std::string text, content_type;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(1);
  for (int i = 0; text.find("status=\"404\"") == std::string::npos && std::chrono::steady_clock::now() < deadline;
       ++i) {
    if (i > 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    auto r = client->Get("/metrics");
    ASSERT_TRUE(r);
    text = r->body;
    content_type = r->get_header_value("Content-Type");
  }
  EXPECT_EQ(content_type.rfind("text/plain; version=0.0.4", 0), 0u);
  EXPECT_NE(text.find("vesseltune_http_requests_total{method=\"GET\",route=\"/api/runs/{id}\",status=\"200\"} 1"),
            std::string::npos) << text;
  EXPECT_NE(text.find("vesseltune_http_requests_total{method=\"GET\",route=\"/api/runs/{id}\",status=\"404\"} 1"),
            std::string::npos) << text;
  EXPECT_NE(text.find("vesseltune_http_request_duration_seconds_bucket{le=\"+Inf\"}"), std::string::npos);
  EXPECT_NE(text.find("vesseltune_runs_stored 1\n"), std::string::npos);
  EXPECT_NE(text.find("vesseltune_jobs{state=\"running\"} 0"), std::string::npos);
  EXPECT_NE(text.find("vesseltune_simulation_steps_total 1000\n"), std::string::npos);
  EXPECT_NE(text.find("vesseltune_simulation_steps_per_second "), std::string::npos);
}

TEST(Api, OpenApiDescribesEveryRoute) {
  TestServer server;
  auto r = server.Client()->Get("/api/openapi.yaml");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->get_header_value("Content-Type"), "application/yaml");
  EXPECT_EQ(r->body.rfind("openapi: 3.", 0), 0u);
  for (const char* path : {"/api/health:", "/metrics:", "/api/scenarios:", "/api/scenarios/{name}:",
                           "/api/controllers:", "/api/controllers/{name}:", "/api/runs:", "/api/runs/{id}:",
                           "/api/runs/{id}/series:", "/api/runs/{id}.csv:", "/api/compare:", "/api/comparisons/{id}:",
                           "/api/tunings:", "/api/tunings/{id}:", "/api/tunings/{id}/evaluations:",
                           "/api/tunings/{id}/events:", "/api/tunings/{id}/cancel:", "/api/tunings/{id}/resume:",
                           "/api/openapi.yaml:"}) {
    EXPECT_NE(r->body.find(std::string("  ") + path), std::string::npos) << path;
  }
}

TEST(Api, KnownPathWithAnotherMethodIs405WithAllow) {
  TestServer server;
  auto r = server.Client()->Put("/api/runs", "{}", kJson);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 405);
  EXPECT_EQ(r->get_header_value("Allow"), "GET, POST");
  EXPECT_EQ(server.Client()->Put("/api/runs/1", "{}", kJson)->get_header_value("Allow"), "DELETE, GET, PATCH");
  EXPECT_EQ(Body(r)["error"]["code"], "method_not_allowed");
}

TEST(Api, WritesNeedTheTokenReadsDoNot) {
  ServerOptions options;
  options.token = "s3cret";
  TestServer server(options);
  auto anonymous = server.Client();
  auto r = anonymous->Post("/api/runs", ShortRun().dump(), kJson);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 401);
  EXPECT_EQ(Body(r)["error"]["code"], "unauthorized");
  EXPECT_EQ(server.Client("wrong")->Post("/api/runs", ShortRun().dump(), kJson)->status, 401);
  EXPECT_EQ(server.Client("s3cret")->Post("/api/runs", ShortRun().dump(), kJson)->status, 201);
  EXPECT_EQ(anonymous->Get("/api/runs/1")->status, 200);
  EXPECT_EQ(anonymous->Delete("/api/runs/1")->status, 401);
}

TEST(Api, TuningsAreListedAndReadFromTheDatabase) {
  TestServer server;
  db::Database database(server.db_path());
  db::NewJob job = StoredJob("nightly");
  const int64_t id = database.CreateJob(job);
  ASSERT_TRUE(database.SetJobStatus(id, db::JobStatus::kRunning));
  for (int i = 0; i < 3; ++i) {
    db::NewEvaluation e;
    e.index = i;
    e.params_json = R"({"kp_1":)" + std::to_string(10 + i) + "}";
    e.objective = 5.0 - i;
    EvaluationRecord record;  // the tuner's record, as the server stores it beside each evaluation
    record.index = i;
    record.params = {{"kp_1", 10.0 + i}};
    record.objective = e.objective;
    e.metrics_json = EvaluationToJson(record).dump();
    database.AppendEvaluation(id, e);
  }
  auto client = server.Client();
  const json list = Body(client->Get("/api/tunings?label=nightly&limit=1"));
  ASSERT_EQ(list["items"].size(), 1u);
  const json one = Body(client->Get(("/api/tunings/" + std::to_string(id)).c_str()));
  EXPECT_EQ(one["id"], id);
  EXPECT_EQ(one["label"], "nightly");
  EXPECT_EQ(one["status"], "running");
  EXPECT_EQ(one["evaluations"], 3);
  EXPECT_EQ(one["best"]["objective"], 3.0);
  EXPECT_EQ(one["best"]["params"]["kp_1"], 12);
  EXPECT_EQ(one["spec"]["max_evals"], 3);
  EXPECT_TRUE(one["elapsed_s"].is_number());

  const std::string evals = one["links"]["evaluations"];
  const json first = Body(client->Get((evals + "?limit=2").c_str()));
  ASSERT_EQ(first["items"].size(), 2u);
  EXPECT_EQ(first["items"][0]["index"], 0);
  EXPECT_EQ(first["items"][1]["objective"], 4.0);
  const json second = Body(client->Get((evals + "?limit=2&cursor=" + first["next_cursor"].get<std::string>()).c_str()));
  ASSERT_EQ(second["items"].size(), 1u);
  EXPECT_EQ(second["items"][0]["index"], 2);
}

TEST(Api, CancelAndResumeFollowTheJobState) {
  TestServer server;
  db::Database database(server.db_path());
  const int64_t queued = database.CreateJob(StoredJob());
  const int64_t interrupted = database.CreateJob(StoredJob());
  ASSERT_TRUE(database.SetJobStatus(interrupted, db::JobStatus::kInterrupted));
  auto client = server.Client();
  const std::string q = "/api/tunings/" + std::to_string(queued);
  const std::string i = "/api/tunings/" + std::to_string(interrupted);

  EXPECT_EQ(client->Post((q + "/resume").c_str(), "", kJson)->status, 409);
  auto r = client->Post((q + "/cancel").c_str(), "", kJson);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 202);
  EXPECT_EQ(Body(r)["status"], "cancelled");
  EXPECT_EQ(Body(client->Get(q.c_str()))["status"], "cancelled");
  EXPECT_EQ(Body(client->Post((q + "/cancel").c_str(), "", kJson))["error"]["code"], "conflict");
  EXPECT_EQ(client->Post((q + "/resume").c_str(), "", kJson)->status, 409);
  // An interrupted job can be cancelled for good.
  EXPECT_EQ(Body(client->Post((i + "/cancel").c_str(), "", kJson))["status"], "cancelled");
}

TEST(Api, StaticFilesWithTypesAndCaching) {
  TempDir web;
  std::filesystem::create_directories(web.path() + "/assets");
  std::ofstream(web.path() + "/index.html") << "<!doctype html><title>vesseltune</title>";
  std::ofstream(web.path() + "/assets/app.3f2a9c1b.js") << "console.log(1)";
  std::ofstream(web.path() + "/style.css") << "body{}";
  ServerOptions options;
  options.web_dir = web.path();
  TestServer server(options);
  auto client = server.Client();

  auto index = client->Get("/");
  ASSERT_TRUE(index);
  EXPECT_EQ(index->status, 200);
  EXPECT_EQ(index->get_header_value("Content-Type"), "text/html; charset=utf-8");
  EXPECT_EQ(index->get_header_value("Cache-Control"), "no-cache");
  EXPECT_NE(index->body.find("vesseltune"), std::string::npos);
  auto js = client->Get("/assets/app.3f2a9c1b.js");
  EXPECT_EQ(js->get_header_value("Content-Type"), "text/javascript; charset=utf-8");
  EXPECT_EQ(js->get_header_value("Cache-Control"), "public, max-age=31536000, immutable");
  EXPECT_EQ(client->Get("/style.css")->get_header_value("Content-Type"), "text/css; charset=utf-8");
  EXPECT_EQ(client->Get("/missing.js")->status, 404);
  // The API is never shadowed by the files.
  EXPECT_EQ(client->Get("/api/health")->status, 200);
}

}  // namespace
}  // namespace vt::testing
