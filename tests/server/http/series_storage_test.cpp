// POST /api/runs stores the series compressed: lossless by default (read back
// bit-exact through the API), float32 when asked ("storage": {"series":
// "float32"}, lossy, "t" kept exact); a bad storage option is a 422 naming it.
#include <gtest/gtest.h>

#include <cmath>

#include "db/database.h"
#include "test_server.h"

namespace vt::testing {
namespace {

constexpr const char* kJson = "application/json";

json RunBody(const json& storage) {
  json body = {{"scenario", "calm"}, {"controller", "pid"}, {"overrides", {{"T", 5.0}}}};
  if (!storage.is_null()) body["storage"] = storage;
  return body;
}

TEST(SeriesStorageApi, LosslessByDefaultFloat32WhenAsked) {
  TestServer server;
  auto client = server.Client();
  auto a = client->Post("/api/runs", RunBody(nullptr).dump(), kJson);
  ASSERT_EQ(a->status, 201) << a->body;
  auto b = client->Post("/api/runs", RunBody({{"series", "float32"}}).dump(), kJson);
  ASSERT_EQ(b->status, 201) << b->body;
  auto c = client->Post("/api/runs", RunBody({{"series", "lossless"}}).dump(), kJson);
  ASSERT_EQ(c->status, 201) << c->body;
  const int64_t lossless = ParseJson(a->body)["id"], lossy = ParseJson(b->body)["id"];

  db::Database database(server.db_path());
  auto& conn = database.connection();
  EXPECT_EQ(conn.QueryInt("SELECT count(*) FROM run_series WHERE encoding = 0"), 0);
  EXPECT_EQ(conn.QueryInt("SELECT count(*) FROM run_series WHERE run_id = " + std::to_string(lossy) +
                          " AND encoding = 2"),
            40);  // every channel but "t"
  const auto exact = database.GetSeries(lossless), rounded = database.GetSeries(lossy);
  ASSERT_TRUE(exact && rounded);
  // The same deterministic run: the float32 copy is the float32 of each value.
  for (size_t ch = 0; ch < exact->channels.size(); ++ch) {
    for (size_t i = 0; i < exact->channels[ch].size(); ++i) {
      const double v = exact->channels[ch][i];
      const double want = exact->names[ch] == "t" ? v : static_cast<double>(static_cast<float>(v));
      ASSERT_TRUE(rounded->channels[ch][i] == want || (std::isnan(want) && std::isnan(rounded->channels[ch][i])))
          << exact->names[ch] << "[" << i << "]";
    }
  }
  // The API's full series is the stored one, every sample.
  auto series = client->Get("/api/runs/" + std::to_string(lossless) + "/series?channels=x");
  ASSERT_EQ(series->status, 200);
  const json x = ParseJson(series->body)["channels"][0]["values"];
  ASSERT_EQ(x.size(), exact->channels[1].size());
  for (size_t i = 0; i < x.size(); ++i) ASSERT_EQ(x[i].get<double>(), exact->channels[1][i]) << i;
}

TEST(SeriesStorageApi, ABadStorageOptionIsA422NamingIt) {
  TestServer server;
  auto client = server.Client();
  for (const json& bad : {json{{"series", "float16"}}, json{{"compress", true}}, json("float32"),
                          json{{"series", 32}}}) {
    auto r = client->Post("/api/runs", RunBody(bad).dump(), kJson);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 422) << bad.dump() << ": " << r->body;
    const std::string field = ParseJson(r->body)["error"]["field"];
    EXPECT_EQ(field.rfind("storage", 0), 0u) << field;
  }
}

}  // namespace
}  // namespace vt::testing
