// Stored scenarios over a loopback socket: create, list, read, replace,
// delete, the built-ins read-only, names checked, runs keeping the scenario
// they ran, and a user's own vessel on a waypoint path in a Gauss-Markov sea
// with a 20 % mass error, created, run, compared and tuned over three seeds by name.
#include <gtest/gtest.h>

#include <sstream>

#include "test_server.h"

namespace vt::testing {
namespace {

constexpr const char* kJson = "application/json";

json Body(const httplib::Result& r) {
  EXPECT_TRUE(r) << "no response";
  return r ? ParseJson(r->body) : json();
}

/// A user-defined 2 m boat: every coefficient given, none from a built-in.
json MyBoat() {
  return {{"name", "my-boat"}, {"m11", 60.0},  {"m22", 80.0},  {"m33", 12.0},  {"m23", 1.5},  {"m32", 1.5},
          {"d11", 8.0},        {"d22", 20.0},  {"d23", 2.0},   {"d32", 1.0},   {"d33", 6.0},  {"d11q", 4.0},
          {"d22q", 10.0},      {"d33q", 2.0},  {"length", 2.0}};
}

/// The complete scenario: waypoints, Gauss-Markov loads, the controller's
/// model 20 % heavier in surge and sway than the plant.
json SurveyScenario(const std::string& name = "boat-survey") {
  json model = MyBoat();
  model["m11"] = 60.0 * 1.2;
  model["m22"] = 80.0 * 1.2;
  return {{"name", name},
          {"description", "a 2 m boat through three waypoints in slowly varying loads, 20 % mass error"},
          {"vessel", MyBoat()},
          {"controller_vessel", model},
          {"reference",
           {{"kind", "waypoints"},
            {"x0", 0.0},
            {"y0", 0.0},
            {"speed", 0.5},
            {"smoothing", 3.0},
            {"waypoints", {{{"x", 5.0}, {"y", 0.0}}, {{"x", 5.0}, {"y", 4.0}}, {{"x", 0.0}, {"y", 4.0}}}}}},
          {"disturbance",
           {{"gauss_markov", {{"sigma", {2.0, 2.0, 0.5}}, {"time_constant", {30.0, 30.0, 30.0}}, {"seed", 1}}}}},
          {"eta0", {0.2, -0.2, 0.0}},
          {"tau_max", {80.0, 80.0, 30.0}},
          {"tau_min", {-80.0, -80.0, -30.0}},
          {"T", 20.0},
          {"h", 0.05}};
}

TEST(Scenarios, ListHasTheBuiltinsMarked) {
  TestServer server;
  const json list = Body(server.Client()->Get("/api/scenarios"));
  ASSERT_EQ(list["items"].size(), ScenarioNames().size());
  for (const json& item : list["items"]) {
    EXPECT_EQ(item["builtin"], true);
    EXPECT_TRUE(item.contains("reference"));
  }
  EXPECT_EQ(Body(server.Client()->Get("/api/scenarios/calm"))["builtin"], true);
}

TEST(Scenarios, CreateReadReplaceDelete) {
  TestServer server;
  auto client = server.Client();
  auto r = client->Post("/api/scenarios", SurveyScenario().dump(), kJson);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 201) << r->body;
  EXPECT_EQ(r->get_header_value("Location"), "/api/scenarios/boat-survey");
  const json created = Body(r);
  EXPECT_EQ(created["builtin"], false);
  EXPECT_EQ(created["controller_vessel"]["m11"], 72.0);
  EXPECT_EQ(created["reference"]["waypoints"][2]["y"], 4.0);
  EXPECT_TRUE(created["created_at"].is_string());

  EXPECT_EQ(client->Post("/api/scenarios", SurveyScenario().dump(), kJson)->status, 409);
  const json list = Body(client->Get("/api/scenarios"));
  ASSERT_EQ(list["items"].size(), ScenarioNames().size() + 1);
  EXPECT_EQ(list["items"].back()["name"], "boat-survey");
  EXPECT_EQ(list["items"].back()["builtin"], false);

  json changed = SurveyScenario();
  changed.erase("name");
  changed["T"] = 30.0;
  r = client->Put("/api/scenarios/boat-survey", changed.dump(), kJson);
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(Body(client->Get("/api/scenarios/boat-survey"))["T"], 30.0);
  changed["name"] = "other";
  r = client->Put("/api/scenarios/boat-survey", changed.dump(), kJson);
  EXPECT_EQ(r->status, 422);
  EXPECT_EQ(Body(r)["error"]["field"], "scenario.name");
  EXPECT_EQ(client->Put("/api/scenarios/nope", SurveyScenario("nope").dump(), kJson)->status, 404);

  EXPECT_EQ(client->Delete("/api/scenarios/boat-survey")->status, 204);
  EXPECT_EQ(client->Get("/api/scenarios/boat-survey")->status, 404);
  EXPECT_EQ(client->Delete("/api/scenarios/boat-survey")->status, 404);
}

TEST(Scenarios, BuiltinsAreReadOnlyAndNamesAreChecked) {
  TestServer server;
  auto client = server.Client();
  for (const std::string& method : {"PUT", "DELETE"}) {
    auto r = method == "PUT" ? client->Put("/api/scenarios/calm", SurveyScenario("calm").dump(), kJson)
                             : client->Delete("/api/scenarios/calm");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 403) << method;
    EXPECT_EQ(Body(r)["error"]["code"], "forbidden");
    EXPECT_EQ(Body(r)["error"]["field"], "name");
  }
  const std::pair<const char*, const char*> bad[] = {
      {"calm", "scenario.name"}, {"has space", "scenario.name"}, {"-dash-first", "scenario.name"},
      {"calm~1234abcd", "scenario.name"}, {"", "scenario.name"}};
  for (const auto& [name, field] : bad) {
    auto r = client->Post("/api/scenarios", SurveyScenario(name).dump(), kJson);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 422) << name << " " << r->body;
    EXPECT_EQ(Body(r)["error"]["field"], field) << name;
  }
  json no_name = SurveyScenario();
  no_name.erase("name");
  auto r = client->Post("/api/scenarios", no_name.dump(), kJson);
  EXPECT_EQ(Body(r)["error"]["field"], "scenario.name");
  json bad_point = SurveyScenario();
  bad_point["reference"]["waypoints"][2]["x"] = "east";
  r = client->Post("/api/scenarios", bad_point.dump(), kJson);
  EXPECT_EQ(r->status, 422);
  EXPECT_EQ(Body(r)["error"]["field"], "scenario.reference.waypoints[2].x");
}

TEST(Scenarios, ARunKeepsTheScenarioAsItRan) {
  TestServer server;
  auto client = server.Client();
  ASSERT_EQ(client->Post("/api/scenarios", SurveyScenario().dump(), kJson)->status, 201);
  auto r = client->Post("/api/runs", json({{"scenario", "boat-survey"}, {"controller", "pid"}}).dump(), kJson);
  ASSERT_EQ(r->status, 201) << r->body;
  const std::string self = Body(r)["links"]["self"];
  EXPECT_EQ(Body(r)["scenario"], "boat-survey");
  const json before = Body(client->Get(self.c_str()))["scenario_spec"];
  EXPECT_EQ(before["T"], 20.0);

  json changed = SurveyScenario();
  changed["T"] = 10.0;
  changed["vessel"]["m11"] = 99.0;
  ASSERT_EQ(client->Put("/api/scenarios/boat-survey", changed.dump(), kJson)->status, 200);
  EXPECT_EQ(Body(client->Get(self.c_str()))["scenario_spec"], before);
  ASSERT_EQ(client->Delete("/api/scenarios/boat-survey")->status, 204);
  EXPECT_EQ(Body(client->Get(self.c_str()))["scenario_spec"], before);
  r = client->Post("/api/runs", json({{"scenario", "boat-survey"}, {"controller", "pid"}}).dump(), kJson);
  EXPECT_EQ(r->status, 422);
  EXPECT_EQ(Body(r)["error"]["field"], "scenario");
}

TEST(Scenarios, AModifiedScenarioIsStoredAndFilteredUnderItsOwnName) {
  TestServer server;
  auto client = server.Client();
  const json body = {{"scenario", {{"base", "calm"}, {"T", 5.0}, {"reference", {{"kind", "line"}, {"speed", 0.1}}}}},
                     {"controller", "pid"}};
  auto r = client->Post("/api/runs", body.dump(), kJson);
  ASSERT_EQ(r->status, 201) << r->body;
  const std::string name = Body(r)["scenario"];
  EXPECT_EQ(name.substr(0, 5), "calm~");
  ASSERT_EQ(client->Post("/api/runs", json({{"scenario", "calm"}, {"controller", "pid"}, {"overrides", {{"T", 5.0}}}}).dump(), kJson)->status, 201);
  const json derived = Body(client->Get(("/api/runs?scenario=" + name).c_str()));
  ASSERT_EQ(derived["items"].size(), 1u);
  EXPECT_EQ(derived["items"][0]["scenario"], name);
  EXPECT_EQ(Body(client->Get("/api/runs?scenario=calm"))["items"].size(), 1u);
}

/// Waits for a tuning job to finish by polling it (a bounded wait, generous for
/// a sanitizer build); {} when it did not.
json WaitForJob(httplib::Client& client, const std::string& self) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(10);
  while (std::chrono::steady_clock::now() < deadline) {
    const json job = Body(client.Get(self.c_str()));
    const std::string status = job.value("status", "");
    if (status != "queued" && status != "running") return job;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return {};
}

TEST(Scenarios, AUsersBoatIsCreatedRunComparedAndTunedOverThreeSeedsByName) {
  TestServer server;
  auto client = server.Client();
  ASSERT_EQ(client->Post("/api/scenarios", SurveyScenario().dump(), kJson)->status, 201);

  // Run by name: the controller was given the heavier model, the plant the true one.
  auto r = client->Post("/api/runs", json({{"scenario", "boat-survey"}, {"controller", "tlc"}}).dump(), kJson);
  ASSERT_EQ(r->status, 201) << r->body;
  const json run = Body(client->Get(Body(r)["links"]["self"].get<std::string>().c_str()));
  EXPECT_EQ(run["scenario"], "boat-survey");
  EXPECT_EQ(run["scenario_spec"]["controller_vessel"]["m11"], 72.0);
  EXPECT_EQ(run["scenario_spec"]["vessel"]["m11"], 60.0);
  EXPECT_EQ(run["status"], "done");
  EXPECT_EQ(run["samples"], 401);
  // The model error is what the controller was given: without it the run differs.
  r = client->Post("/api/runs", json({{"scenario", "boat-survey"}, {"controller", "tlc"},
                                      {"overrides", {{"controller_vessel", nullptr}}}}).dump(), kJson);
  ASSERT_EQ(r->status, 201) << r->body;
  EXPECT_NE(Body(r)["scenario"], "boat-survey") << "without the model error it is another scenario";
  EXPECT_NE(Body(r)["metrics"]["itae_sum"], run["metrics"]["itae_sum"]);

  // Compare by name.
  r = client->Post("/api/compare",
                   json({{"scenario", "boat-survey"}, {"controllers", {"tlc", "pid"}}}).dump(), kJson);
  ASSERT_EQ(r->status, 201) << r->body;
  const json cmp = Body(r);
  ASSERT_EQ(cmp["table"].size(), 2u);
  for (const json& id : cmp["run_ids"]) {
    EXPECT_EQ(Body(client->Get(("/api/runs/" + id.dump()).c_str()))["scenario"], "boat-survey");
  }

  // Tuned robustly over three Gauss-Markov seeds of the stored scenario.
  json scenarios = json::array();
  for (int seed : {1, 2, 3}) {
    scenarios.push_back({{"base", "boat-survey"}, {"disturbance", {{"gauss_markov", {{"seed", seed}}}}}});
  }
  const json spec = {{"controller", "pid"},
                     {"scenarios", scenarios},
                     {"parameters", {{{"name", "kp_1"}, {"min", 1.0}, {"max", 400.0}}}},
                     {"algorithm", "LN_BOBYQA"},
                     {"max_evals", 10},
                     {"seed", 1},
                     {"label", "three-seeds"}};
  r = client->Post("/api/tunings", spec.dump(), kJson);
  ASSERT_EQ(r->status, 202) << r->body;
  const json job = WaitForJob(*client, Body(r)["links"]["self"]);
  ASSERT_EQ(job["status"], "done") << job.dump();
  EXPECT_EQ(job["evaluations"], 10);
  // The stored spec holds the three scenarios whole: three seeds, one plant, one model.
  const json& stored = job["spec"]["scenarios"];
  ASSERT_EQ(stored.size(), 3u);
  std::set<std::string> names;
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(stored[i]["disturbance"]["gauss_markov"]["seed"], i + 1);
    EXPECT_EQ(stored[i]["controller_vessel"]["m11"], 72.0);
    names.insert(stored[i]["name"].get<std::string>());
  }
  EXPECT_EQ(names.size(), 3u) << "each seed is a scenario of its own name";
  EXPECT_TRUE(std::isfinite(job["best"]["objective"].get<double>()));

  // An ensemble entry resolves the stored name as its base too.
  const json ensemble_spec = {
      {"controller", "pid"},
      {"scenarios", {{{"ensemble", {{"base", "boat-survey"}, {"samples", 3}, {"seed", 5},
                                    {"vary", {{"vessel.m11", {{"rel_uniform", 0.1}}}}}}}}}},
      {"parameters", {{{"name", "kp_1"}, {"min", 1.0}, {"max", 400.0}}}},
      {"algorithm", "LN_BOBYQA"},
      {"max_evals", 4},
      {"seed", 1}};
  r = client->Post("/api/tunings", ensemble_spec.dump(), kJson);
  ASSERT_EQ(r->status, 202) << r->body;
  const json ensemble_job = WaitForJob(*client, Body(r)["links"]["self"]);
  ASSERT_EQ(ensemble_job["status"], "done") << ensemble_job.dump();
  const json& base = ensemble_job["spec"]["scenarios"][0]["ensemble"]["base"];
  EXPECT_EQ(base["name"], "boat-survey") << "stored whole, not by a name that may change";
  EXPECT_EQ(base["controller_vessel"]["m11"], 72.0);
}

}  // namespace
}  // namespace vt::testing
