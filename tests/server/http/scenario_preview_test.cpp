// POST /api/scenarios/preview over a loopback socket: the reference path and
// the true disturbance on the step grid, decimated to `points`, checked
// against the engine's own formulas; hostile bodies get 400/422 naming the field.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/disturbance.h"
#include "engine/scenario.h"
#include "test_server.h"

namespace vt::testing {
namespace {

constexpr const char* kJson = "application/json";

httplib::Result Preview(httplib::Client& client, const json& body) {
  return client.Post("/api/scenarios/preview", body.dump(), kJson);
}

TEST(ScenarioPreview, PaperCircleAndDisturbanceOnTheStepGrid) {
  TestServer server;
  auto client = server.Client();
  const auto r = Preview(*client, {{"scenario", "paper-case2"}, {"points", 2000}});
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const json p = ParseJson(r->body);
  EXPECT_EQ(p["name"], "paper-case2");
  EXPECT_EQ(p["points"], 2000);
  const json& t = p["t"];
  ASSERT_EQ(t.size(), 2000u);
  EXPECT_EQ(t.front(), 0.0);
  EXPECT_DOUBLE_EQ(t.back().get<double>(), 300.0);
  for (const char* key : {"x_d", "y_d", "psi_d"}) ASSERT_EQ(p["reference"][key].size(), 2000u) << key;
  for (const char* key : {"b1", "b2", "b3"}) ASSERT_EQ(p["disturbance"][key].size(), 2000u) << key;
  EXPECT_TRUE(p["disturbance"]["current"].is_null());
  EXPECT_EQ(p["reference"]["kind"], "circle");

  // The paper's circle: x_d = R sin(w t), y_d = R (1 - cos(w t)), psi_d = w t.
  const Scenario s = FindScenario("paper-case2");
  for (size_t i = 0; i < t.size(); i += 97) {
    const double ti = t[i].get<double>();
    // Every time is a step of the grid (k h), so a run's samples line up with it.
    EXPECT_NEAR(ti / s.h, std::round(ti / s.h), 1e-6) << ti;
    EXPECT_NEAR(p["reference"]["x_d"][i].get<double>(), 2.5 * std::sin(0.02 * ti), 1e-9);
    EXPECT_NEAR(p["reference"]["y_d"][i].get<double>(), 2.5 * (1.0 - std::cos(0.02 * ti)), 1e-9);
    EXPECT_NEAR(p["reference"]["psi_d"][i].get<double>(), 0.02 * ti, 1e-9);
    const Vec3 b = EvalDisturbance(s.disturbance, ti);
    EXPECT_NEAR(p["disturbance"]["b1"][i].get<double>(), b(0), 1e-9);
    EXPECT_NEAR(p["disturbance"]["b2"][i].get<double>(), b(1), 1e-9);
    EXPECT_NEAR(p["disturbance"]["b3"][i].get<double>(), b(2), 1e-9);
  }
  // paper-case2's disturbance is not zero (eq. (67) is ten times case 1's).
  EXPECT_GT(std::abs(p["disturbance"]["b1"][0].get<double>()), 1.0);
}

TEST(ScenarioPreview, AnEditedScenarioObjectWithFewerStepsThanPointsGivesEveryStep) {
  TestServer server;
  auto client = server.Client();
  const json scenario = {{"base", "calm"},
                         {"T", 2.0},
                         {"h", 0.05},
                         {"reference", {{"kind", "line"}, {"speed", 0.5}, {"psi0", 0.0}, {"x0", 1.0}, {"y0", -1.0}}},
                         {"disturbance", {{"axes", {{{"constant", 3.0}}, {{"constant", 0.0}}, {{"constant", -2.0}}}}}}};
  const auto r = Preview(*client, {{"scenario", scenario}});
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const json p = ParseJson(r->body);
  ASSERT_EQ(p["t"].size(), 41u);  // 2 s / 0.05 s = 40 steps, both ends
  EXPECT_EQ(p["points"], 41);
  for (size_t i = 0; i < 41; ++i) {
    const double ti = 0.05 * static_cast<double>(i);
    EXPECT_NEAR(p["t"][i].get<double>(), ti, 1e-12);
    EXPECT_NEAR(p["reference"]["x_d"][i].get<double>(), 1.0 + 0.5 * ti, 1e-9);
    EXPECT_NEAR(p["reference"]["y_d"][i].get<double>(), -1.0, 1e-9);
    EXPECT_EQ(p["disturbance"]["b1"][i], 3.0);
    EXPECT_EQ(p["disturbance"]["b3"][i], -2.0);
  }
}

TEST(ScenarioPreview, TheLongestHorizonTheBudgetAllowsAnswersAtMostTheMaximumPoints) {
  TestServer server;
  auto client = server.Client();
  // 1,000,000 steps (the default budget) previewed at 10,000 points: no step loop runs.
  const auto r = Preview(*client, {{"scenario", {{"base", "paper-case1"}, {"T", 10000.0}}}, {"points", 10000}});
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body.substr(0, 300);
  const json p = ParseJson(r->body);
  EXPECT_EQ(p["t"].size(), 10000u);
  EXPECT_DOUBLE_EQ(p["t"].back().get<double>(), 10000.0);
}

struct Hostile {
  const char* name;
  std::string body;
  int status;
  const char* code;
  json field;
};

TEST(ScenarioPreview, HostileBodiesGetTheirStatusAndField) {
  TestServer server;
  auto client = server.Client();
  const std::vector<Hostile> table = {
      {"not JSON", R"({"scenario":)", 400, "malformed_json", nullptr},
      {"NaN", R"({"scenario":"calm","points":NaN})", 400, "malformed_json", nullptr},
      {"array body", "[1]", 422, "invalid_field", "body"},
      {"huge points", R"({"scenario":"calm","points":1e12})", 422, "invalid_field", "points"},
      {"points over the maximum", R"({"scenario":"calm","points":10001})", 422, "invalid_field", "points"},
      {"one point", R"({"scenario":"calm","points":1})", 422, "invalid_field", "points"},
      {"negative points", R"({"scenario":"calm","points":-5})", 422, "invalid_field", "points"},
      {"fractional points", R"({"scenario":"calm","points":2.5})", 422, "invalid_field", "points"},
      {"points as a string", R"({"scenario":"calm","points":"2000"})", 422, "invalid_field", "points"},
      {"no scenario", R"({"points":100})", 422, "invalid_field", "scenario"},
      {"unknown scenario", R"({"scenario":"atlantis"})", 422, "invalid_field", "scenario"},
      {"scenario of the wrong type", R"({"scenario":42})", 422, "invalid_field", "scenario"},
      {"negative mass", R"({"scenario":{"base":"calm","vessel":{"m11":-1}}})", 422, "invalid_field",
       "scenario.vessel.m11"},
      {"unknown reference kind", R"({"scenario":{"base":"calm","reference":{"kind":"spiral"}}})", 422,
       "invalid_field", "scenario.reference.kind"},
      {"zero step", R"({"scenario":{"base":"calm","h":0}})", 422, "invalid_field", "scenario.h"},
      {"horizon over the step budget", R"({"scenario":{"base":"calm","T":1e9}})", 422, "invalid_field",
       "scenario.T"},
      {"bad override", R"({"scenario":"calm","overrides":{"h":-1}})", 422, "invalid_field", "overrides.h"},
      {"unknown key", R"({"scenario":"calm","controller":"pid"})", 422, "invalid_field", "controller"},
  };
  for (const Hostile& c : table) {
    const auto r = client->Post("/api/scenarios/preview", c.body, kJson);
    ASSERT_TRUE(r) << c.name;
    EXPECT_EQ(r->status, c.status) << c.name << ": " << r->body;
    const json e = ParseJson(r->body);
    EXPECT_EQ(e["error"]["code"], c.code) << c.name << ": " << r->body;
    if (c.field.is_null()) {
      EXPECT_FALSE(e["error"].contains("field") && !e["error"]["field"].is_null()) << c.name << ": " << r->body;
    } else {
      EXPECT_EQ(e["error"]["field"], c.field) << c.name << ": " << r->body;
    }
  }
  // Still serving after all of them.
  const auto ok = Preview(*client, {{"scenario", "calm"}, {"points", 10}});
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 200);
}

}  // namespace
}  // namespace vt::testing
