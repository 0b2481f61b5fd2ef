// Tuning jobs through the API: started on the worker pool, followed over SSE
// to the end with every evaluation stored; cancelled; interrupted by a server
// stop and resumed on a new server to the full budget.
#include <gtest/gtest.h>

#include <thread>

#include "db/database.h"
#include "test_server.h"

namespace vt::testing {
namespace {

json SmallSpec(int max_evals) {
  return {{"controller", "pid"},
          {"scenarios", {{{"base", "calm"}, {"T", 5.0}}}},
          {"parameters", {{{"name", "kp_1"}, {"min", 1.0}, {"max", 200.0}}, {{"name", "kd_1"}, {"min", 1.0}, {"max", 200.0}}}},
          {"algorithm", "LN_BOBYQA"},
          {"max_evals", max_evals},
          {"seed", 3},
          {"label", "test"}};
}

struct Event {
  std::string type;
  json data;
};

std::vector<Event> FollowEvents(TestServer& server, int64_t id) {
  std::string text;
  auto r = server.Client()->Get(("/api/tunings/" + std::to_string(id) + "/events").c_str(), [&](const char* d, size_t n) {
    text.append(d, n);
    return true;
  });
  EXPECT_TRUE(r);
  std::vector<Event> events;
  Event current;
  std::stringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("event: ", 0) == 0) current.type = line.substr(7);
    if (line.rfind("data: ", 0) == 0) current.data = ParseJson(line.substr(6));
    if (line.empty() && !current.type.empty()) {
      events.push_back(current);
      current = {};
    }
  }
  return events;
}

json Get(TestServer& server, const std::string& path) { return ParseJson(server.Client()->Get(path.c_str())->body); }

int64_t Start(TestServer& server, const json& spec) {
  auto r = server.Client()->Post("/api/tunings", spec.dump(), "application/json");
  EXPECT_TRUE(r);
  EXPECT_EQ(r->status, 202) << r->body;
  const json job = ParseJson(r->body);
  EXPECT_EQ(r->get_header_value("Location"), job["links"]["self"]);
  return job["id"].get<int64_t>();
}

TEST(Tunings, JobRunsOnThePoolStreamsEveryEvaluationAndStoresThem) {
  TestServer server;
  const int64_t id = Start(server, SmallSpec(6));
  const std::vector<Event> events = FollowEvents(server, id);
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.front().type, "state");
  EXPECT_EQ(events.back().type, "state");
  EXPECT_EQ(events.back().data["state"], "done");
  std::vector<double> objectives;
  for (const Event& e : events) {
    if (e.type != "evaluation") continue;
    EXPECT_EQ(e.data["index"], static_cast<long>(objectives.size()));  // in order, none missing
    objectives.push_back(e.data["objective"]);
  }
  ASSERT_EQ(objectives.size(), 6u);

  const json job = Get(server, "/api/tunings/" + std::to_string(id));
  EXPECT_EQ(job["status"], "done");
  EXPECT_EQ(job["label"], "test");
  EXPECT_EQ(job["evaluations"], 6);
  EXPECT_DOUBLE_EQ(job["best"]["objective"].get<double>(), *std::min_element(objectives.begin(), objectives.end()));
  EXPECT_TRUE(job["best"]["params"].contains("kp_1"));
  EXPECT_EQ(Get(server, "/api/tunings/" + std::to_string(id) + "/evaluations?limit=100")["items"].size(), 6u);
  // keep_runs "best" (the default): the best point's run is stored and can be opened.
  ASSERT_EQ(job["result"]["best_runs"].size(), 1u);
  EXPECT_EQ(server.Client()->Get(("/api/runs/" + job["result"]["best_runs"][0].dump()).c_str())->status, 200);
  EXPECT_EQ(Get(server, "/api/tunings?label=test&limit=1")["items"][0]["id"], id);
}

TEST(Tunings, CancelStopsARunningJobWithinAnEvaluation) {
  TestServer server;
  // A global search of slow evaluations: it cannot converge and finish on its
  // own before the cancel arrives.
  json spec = SmallSpec(100000);
  spec["algorithm"] = "GN_DIRECT_L";
  spec["local_refine"] = false;
  spec["scenarios"][0]["T"] = 60.0;
  const int64_t id = Start(server, spec);
  const std::string self = "/api/tunings/" + std::to_string(id);
  while (Get(server, self)["evaluations"].get<long>() < 2) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  auto r = server.Client()->Post((self + "/cancel").c_str(), "", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 202);
  const std::vector<Event> events = FollowEvents(server, id);
  EXPECT_EQ(events.back().data["state"], "cancelled");
  const json job = Get(server, self);
  EXPECT_EQ(job["status"], "cancelled");
  EXPECT_LT(job["evaluations"].get<long>(), 1000);
}

TEST(Tunings, AJobInterruptedByAStopResumesOnANewServerToTheFullBudget) {
  TempDir dir;
  const std::string db_path = dir.path() + "/resume.db";
  const int budget = 40;
  int64_t id = 0;
  long stored_before = 0;
  {
    TestServer server({}, db_path);
    json spec = SmallSpec(budget);
    spec["scenarios"][0]["T"] = 60.0;  // slow enough to be stopped midway
    id = Start(server, spec);
    while (Get(server, "/api/tunings/" + std::to_string(id))["evaluations"].get<long>() < 3) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    server.Stop();
    db::Database database(db_path);
    const auto job = database.GetJob(id);
    ASSERT_TRUE(job);
    EXPECT_EQ(job->status, db::JobStatus::kInterrupted);
    stored_before = job->evaluations;
    ASSERT_LT(stored_before, budget);
  }
  TestServer server({}, db_path);
  const std::string self = "/api/tunings/" + std::to_string(id);
  auto r = server.Client()->Post((self + "/resume").c_str(), "", "application/json");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 202) << r->body;
  const std::vector<Event> events = FollowEvents(server, id);
  EXPECT_EQ(events.back().data["state"], "done");
  long streamed = 0;
  for (const Event& e : events) streamed += e.type == "evaluation" ? 1 : 0;
  EXPECT_EQ(streamed, budget - stored_before);  // replayed ones are not run or sent again
  const json job = Get(server, self);
  EXPECT_EQ(job["status"], "done");
  EXPECT_EQ(job["evaluations"], budget);
  const json evaluations = Get(server, self + "/evaluations?limit=1000");
  ASSERT_EQ(evaluations["items"].size(), static_cast<size_t>(budget));
  for (int i = 0; i < budget; ++i) EXPECT_EQ(evaluations["items"][i]["index"], i);
}

}  // namespace
}  // namespace vt::testing
