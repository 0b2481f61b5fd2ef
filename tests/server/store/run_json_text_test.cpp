// RunToJsonText splices the stored JSON columns in as text: for columns this
// program wrote it is byte for byte RunToJson's dump; a column that is not
// JSON becomes a string; user text that looks like the placeholder cannot
// move the splice.
#include <gtest/gtest.h>

#include "server/store/run_storage.h"

namespace vt {
namespace {

db::RunRow Row() {
  db::RunRow r;
  r.id = 7;
  r.created_at_ms = 1'797'000'000'000;
  r.label = "nightly";
  r.tags = {"a", "b"};
  r.scenario = "paper-case1";
  r.scenario_json = json{{"name", "paper-case1"}, {"T", 300.0}, {"h", 0.01}}.dump();
  r.controller = "tlc";
  r.params_json = json{{"k_pd", 1.5}, {"h1", 1e-4}, {"omega_21", 0.1 + 0.2}}.dump();
  r.metrics_json = json{{"itae", {2.991, 2.643, 0.102}}, {"steps", 30000}, {"diverged", false}}.dump();
  r.itae = {2.991, 2.643, 0.102};
  r.itae_sum = 5.736;
  r.samples = 30001;
  r.channels = 41;
  return r;
}

json WithLinks(json j) {
  j["links"] = {{"self", "/api/runs/7"}};
  return j;
}

TEST(RunJsonText, IsRunToJsonsBytesForColumnsThisProgramWrote) {
  const db::RunRow r = Row();
  const json links = {{"links", {{"self", "/api/runs/7"}}}};
  EXPECT_EQ(RunToJsonText(r, false, links), WithLinks(RunToJson(r, false)).dump());
  EXPECT_EQ(RunToJsonText(r, true, links), WithLinks(RunToJson(r, true)).dump());
}

TEST(RunJsonText, AColumnThatIsNotJsonIsAString) {
  db::RunRow r = Row();
  r.params_json = "{not json";
  r.metrics_json = "\xff\xfe";  // not UTF-8 either
  const json j = json::parse(RunToJsonText(r, false));
  EXPECT_EQ(j["params"], "{not json");
  EXPECT_TRUE(j["metrics"].is_string());
  EXPECT_EQ(j["tags"], (json{"a", "b"}));
}

TEST(RunJsonText, PlaceholderLookalikesInUserTextStayText) {
  db::RunRow r = Row();
  r.label = "\x01";
  r.tags = {"\"params\":\"\x01\"", "\x01"};
  const json j = json::parse(RunToJsonText(r, true));
  EXPECT_EQ(j["label"], "\x01");
  EXPECT_EQ(j["tags"][0], "\"params\":\"\x01\"");
  EXPECT_EQ(j["params"], json::parse(r.params_json));
  EXPECT_EQ(j["scenario_spec"], json::parse(r.scenario_json));
}

}  // namespace
}  // namespace vt
