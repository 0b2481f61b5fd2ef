// Server-Sent Events of a job: every event in order, the stream ends when the
// job ends, Last-Event-ID resumes, streams are capped, a stop ends them. The
// job is a test job on the server's pool (the tuner's jobs use the same path).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include "db/database.h"
#include "test_server.h"

namespace vt::testing {
namespace {

struct ParsedEvent {
  long id{0};
  std::string type;
  std::string data;
};

/// Parses "id: N\nevent: T\ndata: D\n\n" blocks; comment lines (":...") are counted.
std::vector<ParsedEvent> ParseSse(const std::string& text, int* comments = nullptr) {
  std::vector<ParsedEvent> out;
  ParsedEvent current;
  size_t pos = 0;
  while (pos < text.size()) {
    const size_t end = text.find('\n', pos);
    if (end == std::string::npos) break;
    const std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    if (line.empty()) {
      if (!current.type.empty()) out.push_back(current);
      current = {};
    } else if (line[0] == ':') {
      if (comments != nullptr) ++*comments;
    } else if (line.rfind("id: ", 0) == 0) {
      current.id = std::stol(line.substr(4));
    } else if (line.rfind("event: ", 0) == 0) {
      current.type = line.substr(7);
    } else if (line.rfind("data: ", 0) == 0) {
      current.data = line.substr(6);
    }
  }
  return out;
}

/// A job of `evaluations` steps, one "evaluation" event each, `step` apart.
std::shared_ptr<Job> SubmitTestJob(TestServer& server, int evaluations, std::chrono::milliseconds step) {
  db::Database database(server.db_path());
  const int64_t id = database.CreateJob(StoredJob());
  return server.context().jobs.Submit(id, "test", [evaluations, step](Job& job) {
    for (int i = 0; i < evaluations && !job.ShouldStop(); ++i) {
      std::this_thread::sleep_for(step);
      job.events().Append("evaluation", json({{"index", i}, {"objective", 10.0 - i}}).dump());
    }
    if (job.cancel_requested()) job.SetState(db::JobStatus::kCancelled);
    else if (job.interrupt_requested()) job.SetState(db::JobStatus::kInterrupted);
  });
}

std::string EventsPath(const Job& job) { return "/api/tunings/" + std::to_string(job.id()) + "/events"; }

TEST(Sse, ClientReceivesEveryEventInOrderAndTheStreamEndsWithTheJob) {
  TestServer server;
  auto job = SubmitTestJob(server, 5, std::chrono::milliseconds(30));
  ASSERT_NE(job, nullptr);
  std::string received;
  auto client = server.Client();
  const auto start = std::chrono::steady_clock::now();
  auto r = client->Get(EventsPath(*job).c_str(), [&](const char* data, size_t n) {
    received.append(data, n);
    return true;
  });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(r) << httplib::to_string(r.error());
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->get_header_value("Content-Type"), "text/event-stream");
  EXPECT_LT(seconds, 10.0);  // ended with the job, not by a timeout

  const auto events = ParseSse(received);
  ASSERT_EQ(events.size(), 8u) << received;  // queued, running, 5 evaluations, done
  for (size_t i = 0; i < events.size(); ++i) EXPECT_EQ(events[i].id, static_cast<long>(i) + 1);
  EXPECT_EQ(events[0].type, "state");
  EXPECT_EQ(ParseJson(events[0].data)["state"], "queued");
  EXPECT_EQ(ParseJson(events[1].data)["state"], "running");
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(events[2 + i].type, "evaluation");
    EXPECT_EQ(ParseJson(events[2 + i].data)["index"], i);
  }
  EXPECT_EQ(events[7].type, "state");
  EXPECT_EQ(ParseJson(events[7].data)["state"], "done");
  EXPECT_EQ(job->state(), db::JobStatus::kDone);
}

TEST(Sse, LastEventIdResumesAfterThatEvent) {
  TestServer server;
  auto job = SubmitTestJob(server, 3, std::chrono::milliseconds(1));
  while (!job->Finished()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::string received;
  auto client = server.Client();
  auto r = client->Get(EventsPath(*job).c_str(), {{"Last-Event-ID", "3"}}, [&](const char* data, size_t n) {
    received.append(data, n);
    return true;
  });
  ASSERT_TRUE(r);
  const auto events = ParseSse(received);
  ASSERT_EQ(events.size(), 3u) << received;  // evaluations 1, 2 and done
  EXPECT_EQ(events.front().id, 4);
  EXPECT_EQ(events.back().type, "state");
}

TEST(Sse, HeartbeatsKeepAQuietStreamAliveAndCancelEndsIt) {
  ServerOptions options;
  options.heartbeat_ms = 50;
  TestServer server(options);
  auto job = SubmitTestJob(server, 1000, std::chrono::milliseconds(300));
  std::string received;
  // Cancelled once the stream has carried a heartbeat (a comment line), however
  // long a slow build takes to get there.
  std::atomic<bool> heartbeat{false};
  std::thread cancel([&] {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (!heartbeat && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    auto r = server.Client()->Post(("/api/tunings/" + std::to_string(job->id()) + "/cancel").c_str(), "", "application/json");
    EXPECT_TRUE(r && r->status == 202);
  });
  auto r = server.Client()->Get(EventsPath(*job).c_str(), [&](const char* data, size_t n) {
    received.append(data, n);
    if ((!received.empty() && received[0] == ':') || received.find("\n:") != std::string::npos) heartbeat = true;
    return true;
  });
  cancel.join();
  ASSERT_TRUE(r);
  int comments = 0;
  const auto events = ParseSse(received, &comments);
  EXPECT_GT(comments, 0) << received;
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(ParseJson(events.back().data)["state"], "cancelled");
  EXPECT_LT(events.size(), 30u);  // stopped within one evaluation of the cancel, far from 1000
}

TEST(Sse, StreamsBeyondTheCapAre503AndAStoredJobIsOneEvent) {
  ServerOptions options;
  options.max_streams = 1;
  TestServer server(options);
  auto job = SubmitTestJob(server, 20, std::chrono::milliseconds(50));
  std::atomic<bool> first_open{false};
  std::thread holder([&] {
    server.Client()->Get(EventsPath(*job).c_str(), [&](const char*, size_t) {
      first_open = true;
      return true;
    });
  });
  while (!first_open) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  auto second = server.Client()->Get(EventsPath(*job).c_str());
  ASSERT_TRUE(second);
  EXPECT_EQ(second->status, 503);
  EXPECT_EQ(ParseJson(second->body)["error"]["code"], "unavailable");
  holder.join();

  // A job this process is not running: its stored state, then the end.
  db::Database database(server.db_path());
  const int64_t stored = database.CreateJob(StoredJob());
  ASSERT_TRUE(database.SetJobStatus(stored, db::JobStatus::kInterrupted));
  // The first stream's slot is given back when the server has closed it, which
  // may come a moment after its client saw the end: wait for the slot itself.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (server.context().streams.open() > 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(server.context().streams.open(), 0);
  const std::string path = "/api/tunings/" + std::to_string(stored) + "/events";
  auto r = server.Client()->Get(path.c_str());
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const auto events = ParseSse(r->body);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(ParseJson(events[0].data)["state"], "interrupted");
}

TEST(Sse, StoppingTheServerEndsOpenStreamsAndInterruptsTheJob) {
  auto server = std::make_unique<TestServer>();
  auto job = SubmitTestJob(*server, 100000, std::chrono::milliseconds(20));
  std::atomic<bool> open{false};
  std::thread reader([&] {
    server->Client()->Get(EventsPath(*job).c_str(), [&](const char*, size_t) {
      open = true;
      return true;
    });
  });
  while (!open) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const auto start = std::chrono::steady_clock::now();
  server->Stop();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  reader.join();
  EXPECT_LT(seconds, 5.0);
  EXPECT_EQ(job->state(), db::JobStatus::kInterrupted);
}

}  // namespace
}  // namespace vt::testing
