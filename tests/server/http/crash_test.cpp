// The server as a process: kill -9 after runs were created loses none of
// them; SIGTERM stops it with exit status 0 within 5 s even with clients connected.
#include <gtest/gtest.h>

#include <signal.h>

#include "test_server.h"

namespace vt::testing {
namespace {

json RunBody(int i) {
  return {{"scenario", "calm"}, {"controller", "pid"}, {"overrides", {{"T", 5.0 + i}}}, {"tags", {"crash"}}};
}

TEST(Crash, KillNineThenRestartOnTheSameFileKeepsEveryRun) {
  TempDir dir;
  const std::string db = dir.path() + "/crash.db";
  std::map<long, json> created;
  {
    ChildServer server({"--db", db});
    httplib::Client client("127.0.0.1", server.port());
    client.set_read_timeout(60);
    for (int i = 0; i < 8; ++i) {
      auto r = client.Post("/api/runs", RunBody(i).dump(), "application/json");
      ASSERT_TRUE(r);
      ASSERT_EQ(r->status, 201) << r->body;
      const json run = ParseJson(r->body);
      created[run["id"].get<long>()] = run;
    }
    EXPECT_EQ(server.SignalAndWait(SIGKILL), 128 + SIGKILL);
  }
  ChildServer again({"--db", db});
  httplib::Client client("127.0.0.1", again.port());
  for (const auto& [id, run] : created) {
    auto r = client.Get(("/api/runs/" + std::to_string(id)).c_str());
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 200) << "run " << id << " lost";
    const json back = ParseJson(r->body);
    EXPECT_EQ(back["metrics"], run["metrics"]);
    EXPECT_EQ(back["samples"], run["samples"]);
    auto series = client.Get(("/api/runs/" + std::to_string(id) + "/series?channels=x").c_str());
    ASSERT_TRUE(series);
    EXPECT_EQ(ParseJson(series->body)["channels"][0]["values"].size(), run["samples"].get<size_t>());
  }
  const json list = ParseJson(client.Get("/api/runs?tag=crash&limit=100")->body);
  EXPECT_EQ(list["items"].size(), created.size());
  EXPECT_EQ(again.SignalAndWait(SIGTERM), 0);
}

TEST(Crash, SigtermWithConnectedClientsExitsZeroWithinFiveSeconds) {
  TempDir dir;
  ChildServer server({"--db", dir.path() + "/term.db"});
  // An idle keep-alive connection and a request in flight.
  httplib::Client idle("127.0.0.1", server.port());
  idle.set_keep_alive(true);
  ASSERT_EQ(idle.Get("/api/health")->status, 200);
  httplib::Client busy("127.0.0.1", server.port());
  busy.set_read_timeout(60);
  std::thread in_flight([&] { busy.Post("/api/runs", RunBody(200).dump(), "application/json"); });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  double ms = 0;
  EXPECT_EQ(server.SignalAndWait(SIGTERM, &ms), 0);
  EXPECT_LT(ms, 5000.0);
  in_flight.join();
}

TEST(Crash, SigintStopsItToo) {
  TempDir dir;
  ChildServer server({"--db", dir.path() + "/int.db"});
  double ms = 0;
  EXPECT_EQ(server.SignalAndWait(SIGINT, &ms), 0);
  EXPECT_LT(ms, 5000.0);
}

}  // namespace
}  // namespace vt::testing
