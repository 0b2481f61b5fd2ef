// The table of bad requests: each gets its documented status and the one
// error body (code, message, field), and nothing is stored.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "db/database.h"
#include "test_server.h"

namespace vt::testing {
namespace {

constexpr const char* kToken = "tok3n";
constexpr const char* kSecret = "TOP-SECRET-CONTENT";

struct BadRequest {
  const char* name;
  const char* method;
  std::string path;
  std::string body;
  int status;
  const char* code;
  json field;          ///< the expected "field" (null when none)
  bool with_token{true};
  bool raw{false};     ///< sent byte for byte (paths a client library would tidy)
};

std::string RunBody(const std::string& inner) {
  return R"({"scenario":"calm","controller":"pid","overrides":{"T":1})" + std::string(inner.empty() ? "" : ",") + inner + "}";
}

std::string Nested(int depth) { return std::string("{\"a\":") + std::string(depth, '[') + std::string(depth, ']') + "}"; }

std::vector<BadRequest> Table() {
  const std::string big(size_t{1} << 20, ' ');
  return {
      // Not JSON at all: 400 malformed_json.
      {"truncated JSON", "POST", "/api/runs", R"({"scenario":)", 400, "malformed_json", nullptr},
      {"NaN literal", "POST", "/api/runs", RunBody(R"("params":{"kp_1":NaN})"), 400, "malformed_json", nullptr},
      {"Infinity literal", "POST", "/api/runs", R"({"scenario":"calm","controller":"pid","overrides":{"T":Infinity}})", 400, "malformed_json", nullptr},
      {"-Infinity literal", "POST", "/api/runs", RunBody(R"("params":{"kp_1":-Infinity})"), 400, "malformed_json", nullptr},
      {"empty body", "POST", "/api/runs", "", 400, "malformed_json", nullptr},
      {"trailing garbage", "POST", "/api/runs", RunBody("") + " x", 400, "malformed_json", nullptr},
      {"nested too deep", "POST", "/api/runs", Nested(200), 400, "malformed_json", nullptr},
      {"single quotes", "POST", "/api/runs", "{'scenario':'calm'}", 400, "malformed_json", nullptr},
      // JSON, bad values: 422 invalid_field naming the field.
      {"body is an array", "POST", "/api/runs", "[1,2]", 422, "invalid_field", "body"},
      {"missing scenario", "POST", "/api/runs", R"({"controller":"pid"})", 422, "invalid_field", "scenario"},
      {"unknown scenario", "POST", "/api/runs", R"({"scenario":"atlantis","controller":"pid"})", 422, "invalid_field", "scenario"},
      {"scenario wrong type", "POST", "/api/runs", R"({"scenario":42,"controller":"pid"})", 422, "invalid_field", "scenario"},
      {"missing controller", "POST", "/api/runs", R"({"scenario":"calm"})", 422, "invalid_field", "controller"},
      {"unknown controller", "POST", "/api/runs", R"({"scenario":"calm","controller":"lqr"})", 422, "invalid_field", "controller"},
      {"controller wrong type", "POST", "/api/runs", R"({"scenario":"calm","controller":["pid"]})", 422, "invalid_field", "controller"},
      {"unknown parameter", "POST", "/api/runs", RunBody(R"("params":{"nope":1})"), 422, "invalid_field", "params.nope"},
      {"parameter above max", "POST", "/api/runs", RunBody(R"("params":{"kp_1":1e9})"), 422, "invalid_field", "params.kp_1"},
      {"parameter below min", "POST", "/api/runs", RunBody(R"("params":{"kp_1":-1})"), 422, "invalid_field", "params.kp_1"},
      {"parameter wrong type", "POST", "/api/runs", RunBody(R"("params":{"kp_1":"ten"})"), 422, "invalid_field", "params.kp_1"},
      {"params not an object", "POST", "/api/runs", RunBody(R"("params":[1])"), 422, "invalid_field", "params"},
      {"negative h", "POST", "/api/runs", R"({"scenario":"calm","controller":"pid","overrides":{"h":-0.01}})", 422, "invalid_field", "overrides.h"},
      {"zero h", "POST", "/api/runs", R"({"scenario":"calm","controller":"pid","overrides":{"h":0}})", 422, "invalid_field", "overrides.h"},
      {"huge T", "POST", "/api/runs", R"({"scenario":"calm","controller":"pid","overrides":{"T":1e9}})", 422, "invalid_field", "overrides.T"},
      {"T over the step budget", "POST", "/api/runs", R"({"scenario":"calm","controller":"pid","overrides":{"T":20000}})", 422, "invalid_field", "overrides.T"},
      {"T wrong type", "POST", "/api/runs", R"({"scenario":"calm","controller":"pid","overrides":{"T":"long"}})", 422, "invalid_field", "overrides.T"},
      {"unknown override", "POST", "/api/runs", R"({"scenario":"calm","controller":"pid","overrides":{"speed":1}})", 422, "invalid_field", "overrides.speed"},
      {"scenario object bad mass", "POST", "/api/runs", R"({"scenario":{"base":"calm","T":1,"vessel":{"m11":-5}},"controller":"pid"})", 422, "invalid_field", "scenario.vessel.m11"},
      {"scenario object unknown field", "POST", "/api/runs", R"({"scenario":{"base":"calm","colour":"red"},"controller":"pid"})", 422, "invalid_field", "scenario.colour"},
      {"scenario object unknown base", "POST", "/api/runs", R"({"scenario":{"base":"atlantis"},"controller":"pid"})", 422, "invalid_field", "scenario.base"},
      {"tags not an array", "POST", "/api/runs", RunBody(R"("tags":"a,b")"), 422, "invalid_field", "tags"},
      {"tag wrong type", "POST", "/api/runs", RunBody(R"("tags":["a",7])"), 422, "invalid_field", "tags[1]"},
      {"record_every zero", "POST", "/api/runs", RunBody(R"("record_every":0)"), 422, "invalid_field", "record_every"},
      {"record_every fractional", "POST", "/api/runs", RunBody(R"("record_every":1.5)"), 422, "invalid_field", "record_every"},
      {"unknown top-level field", "POST", "/api/runs", RunBody(R"("colour":"red")"), 422, "invalid_field", "colour"},
      {"tau_table for pid", "POST", "/api/runs", RunBody(R"("tau_table":[[0,1,1,1]])"), 422, "invalid_field", "tau_table"},
      {"compare duplicate controller", "POST", "/api/compare", R"({"scenario":"calm","overrides":{"T":1},"controllers":["pid","pid"]})", 422, "invalid_field", "controllers[1]"},
      {"compare unknown controller", "POST", "/api/compare", R"({"scenario":"calm","overrides":{"T":1},"controllers":["lqr"]})", 422, "invalid_field", "controllers[0]"},
      {"compare params of another controller", "POST", "/api/compare", R"({"scenario":"calm","overrides":{"T":1},"controllers":["pid"],"params":{"open_loop":{}}})", 422, "invalid_field", "params.open_loop"},
      {"compare parameter out of bounds", "POST", "/api/compare", R"({"scenario":"calm","overrides":{"T":1},"controllers":["pid","open_loop"],"params":{"pid":{"kp_1":-3}}})", 422, "invalid_field", "params.pid.kp_1"},
      {"compare no controllers", "POST", "/api/compare", R"({"scenario":"calm","controllers":[]})", 422, "invalid_field", "controllers"},
      {"tuning malformed", "POST", "/api/tunings", "{", 400, "malformed_json", nullptr},
      {"tuning unknown controller", "POST", "/api/tunings", R"({"controller":"lqr","scenarios":["calm"]})", 422, "invalid_field", "controller"},
      {"tuning negative budget", "POST", "/api/tunings", R"({"controller":"pid","scenarios":["calm"],"max_evals":-1})", 422, "invalid_field", "max_evals"},
      {"tuning label wrong type", "POST", "/api/tunings", R"({"controller":"pid","scenarios":["calm"],"label":3})", 422, "invalid_field", "label"},
      {"resume a missing job", "POST", "/api/tunings/424242/resume", "", 404, "not_found", nullptr},
      // Size and authorisation.
      {"oversized body", "POST", "/api/runs", RunBody(R"("label":")" + big + "\""), 413, "payload_too_large", nullptr},
      {"missing token", "POST", "/api/runs", RunBody(""), 401, "unauthorized", "Authorization", false},
      {"missing token on delete", "DELETE", "/api/runs/1", "", 401, "unauthorized", "Authorization", false},
      // Query strings and paths: 400 bad_request naming the parameter, 404 for what does not exist.
      {"bad cursor", "GET", "/api/runs?cursor=not-a-cursor", "", 400, "bad_request", "cursor"},
      {"unknown filter", "GET", "/api/runs?colour=red", "", 400, "bad_request", "colour"},
      {"unknown sort field", "GET", "/api/runs?sort=colour", "", 400, "bad_request", "sort"},
      {"bad limit", "GET", "/api/runs?limit=-4", "", 400, "bad_request", "limit"},
      {"bad created_after", "GET", "/api/runs?created_after=yesterday", "", 400, "bad_request", "created_after"},
      {"max_points not a number", "GET", "/api/runs/1/series?max_points=lots", "", 400, "bad_request", "max_points"},
      {"max_points too small", "GET", "/api/runs/1/series?max_points=1", "", 400, "bad_request", "max_points"},
      {"empty channel list", "GET", "/api/runs/1/series?channels=x,,y", "", 400, "bad_request", "channels"},
      {"run id not a number", "GET", "/api/runs/abc", "", 404, "not_found", nullptr},
      {"run that does not exist", "GET", "/api/runs/424242", "", 404, "not_found", nullptr},
      {"series of a missing run", "GET", "/api/runs/424242/series", "", 404, "not_found", nullptr},
      {"csv of a missing run", "GET", "/api/runs/424242.csv", "", 404, "not_found", nullptr},
      {"unknown scenario name", "GET", "/api/scenarios/atlantis", "", 404, "not_found", "name"},
      {"unknown controller name", "GET", "/api/controllers/lqr", "", 404, "not_found", "name"},
      {"unknown api route", "GET", "/api/nothing", "", 404, "not_found", nullptr},
      {"unknown route with POST", "POST", "/api/nothing", "{}", 404, "not_found", nullptr},
      {"missing tuning job", "GET", "/api/tunings/424242", "", 404, "not_found", nullptr},
      {"bad tuning filter", "GET", "/api/tunings?colour=red", "", 400, "bad_request", "colour"},
      {"wrong method", "PATCH", "/api/runs", "{}", 405, "method_not_allowed", nullptr},
      {"retag a missing run", "PATCH", "/api/runs/424242", R"({"tags":["a"]})", 404, "not_found", nullptr},
      {"retag with a wrong type", "PATCH", "/api/runs/1", R"({"tags":"a"})", 422, "invalid_field", "tags"},
      {"retag another field", "PATCH", "/api/runs/1", R"({"tags":[],"controller":"pid"})", 422, "invalid_field", "controller"},
      {"retag without a token", "PATCH", "/api/runs/1", R"({"tags":[]})", 401, "unauthorized", "Authorization", false},
      // Static files: traversal in every spelling, and symlinks out of --web.
      {"dot-dot", "GET", "/../secret.txt", "", 404, "not_found", nullptr, true, true},
      {"encoded dot-dot", "GET", "/%2e%2e/secret.txt", "", 404, "not_found", nullptr, true, true},
      {"encoded dot-dot and slash", "GET", "/%2E%2E%2Fsecret.txt", "", 404, "not_found", nullptr, true, true},
      {"nested encoded dot-dot", "GET", "/assets/..%2f..%2fsecret.txt", "", 404, "not_found", nullptr, true, true},
      {"encoded backslash", "GET", "/..%5csecret.txt", "", 404, "not_found", nullptr, true, true},
      {"symlinked file out", "GET", "/secret-link.txt", "", 404, "not_found", nullptr, true, true},
      {"symlinked folder out", "GET", "/outside/secret.txt", "", 404, "not_found", nullptr, true, true},
  };
}

class BadRequests : public ::testing::Test {
 protected:
  void SetUp() override {
    // <tmp>/web is served; <tmp>/secret.txt beside it must never be.
    const std::string web = dir_.path() + "/web";
    std::filesystem::create_directories(web + "/assets");
    std::ofstream(web + "/index.html") << "<!doctype html>";
    std::ofstream(dir_.path() + "/secret.txt") << kSecret;
    std::filesystem::create_symlink(dir_.path() + "/secret.txt", web + "/secret-link.txt");
    std::filesystem::create_directory_symlink(dir_.path(), web + "/outside");
    ServerOptions options;
    options.token = kToken;
    options.web_dir = web;
    server_ = std::make_unique<TestServer>(options);
  }

  TempDir dir_;
  std::unique_ptr<TestServer> server_;
};

httplib::Result Send(httplib::Client& client, const BadRequest& c) {
  const std::string method = c.method;
  if (method == "GET") return client.Get(c.path.c_str());
  if (method == "POST") return client.Post(c.path.c_str(), c.body, "application/json");
  if (method == "DELETE") return client.Delete(c.path.c_str());
  return client.Patch(c.path.c_str(), c.body, "application/json");
}

TEST_F(BadRequests, EachGetsItsStatusAndErrorBodyAndNothingIsStored) {
  const std::vector<BadRequest> table = Table();
  ASSERT_GE(table.size(), 30u);
  auto with_token = server_->Client(kToken);
  auto without_token = server_->Client();
  for (const BadRequest& c : table) {
    SCOPED_TRACE(c.name);
    int status = 0;
    std::string body;
    if (c.raw) {
      const RawResponse r = SendRaw(server_->port(), std::string(c.method) + " " + c.path +
                                                         " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n");
      status = r.status;
      body = r.body;
    } else {
      auto r = Send(c.with_token ? *with_token : *without_token, c);
      ASSERT_TRUE(r) << "no response: " << httplib::to_string(r.error());
      status = r->status;
      body = r->body;
      EXPECT_EQ(r->get_header_value("Content-Type"), "application/json");
    }
    EXPECT_EQ(status, c.status) << body;
    EXPECT_EQ(body.find(kSecret), std::string::npos);
    const json parsed = json::parse(body, nullptr, false);
    ASSERT_TRUE(parsed.is_object()) << body;
    const json& error = parsed["error"];
    EXPECT_EQ(error["code"], c.code) << body;
    EXPECT_TRUE(error["message"].is_string() && !error["message"].get<std::string>().empty()) << body;
    ASSERT_TRUE(error.contains("field")) << body;
    EXPECT_EQ(error["field"], c.field) << body;
  }
  db::Database database(server_->db_path());
  EXPECT_EQ(database.CountRuns(), 0);
  EXPECT_TRUE(database.ListComparisons(10, "").items.empty());
  EXPECT_TRUE(database.ListJobs({}).items.empty());
  // The server is still fine after all of that.
  auto ok = with_token->Post("/api/runs", RunBody(""), "application/json");
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 201);
}

}  // namespace
}  // namespace vt::testing
