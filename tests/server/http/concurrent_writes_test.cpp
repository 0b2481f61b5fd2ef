// 64 clients POSTing runs at once over loopback while others read: every POST
// is stored (no "database is locked"), no write waits past the busy timeout,
// the -wal file stays under its bound the whole time, and the file is intact
// with exactly the rows written. Then comparisons, runs and a tuning job at
// once: all of them write through the one writer queue.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include "db/database.h"
#include "test_server.h"

namespace vt::testing {
namespace {

constexpr int kWriters = 64;
constexpr int kRunsEach = 10;
constexpr int64_t kWalLimit = 4 << 20;
constexpr size_t kBatchBytes = 1 << 20;

int64_t FileBytes(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0 ? static_cast<int64_t>(st.st_size) : 0;
}

/// The -wal file's largest size while it runs (sampled every millisecond).
class WalSampler {
 public:
  explicit WalSampler(std::string path) : path_(std::move(path)), thread_([this] { Loop(); }) {}
  ~WalSampler() { Stop(); }
  int64_t Stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    return max_.load();
  }

 private:
  void Loop() {
    while (!stop_) {
      const int64_t n = FileBytes(path_);
      if (n > max_) max_ = n;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  std::string path_;
  std::atomic<bool> stop_{false};
  std::atomic<int64_t> max_{0};
  std::thread thread_;
};

TEST(ConcurrentWrites, SixtyFourWritersTenRunsEachNoErrorsWalBoundedIntegrityOk) {
  ServerOptions options;
  options.db_options.wal_limit_bytes = kWalLimit;
  options.db_options.batch_bytes = kBatchBytes;
  TestServer server(options);
  const std::string wal = server.db_path() + "-wal";
  // A 10 s tlc run: 1,001 samples x 41 channels.
  const std::string body =
      json{{"scenario", "calm"}, {"controller", "tlc"}, {"overrides", {{"T", 10.0}}}, {"tags", {"load"}}}.dump();

  std::atomic<bool> stop{false};
  std::atomic<int64_t> wal_max{0};
  std::thread sampler([&] {
    while (!stop) {
      const int64_t n = FileBytes(wal);
      int64_t seen = wal_max.load();
      while (n > seen && !wal_max.compare_exchange_weak(seen, n)) {
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
  std::mutex failures_mutex;
  std::vector<std::string> failures;
  const auto fail = [&](const std::string& what) {
    std::lock_guard<std::mutex> lock(failures_mutex);
    failures.push_back(what);
  };
  // Readers list and fetch while the writers write: in WAL they never wait on the writer.
  std::atomic<int> reads{0};
  std::vector<std::thread> readers;
  for (int r = 0; r < 2; ++r) {
    readers.emplace_back([&] {
      auto client = server.Client();
      while (!stop) {
        auto list = client->Get("/api/runs?limit=50");
        if (!list || list->status != 200) fail("GET /api/runs: " + (list ? list->body : std::string("no answer")));
        ++reads;
      }
    });
  }
  std::vector<std::thread> writers;
  for (int w = 0; w < kWriters; ++w) {
    writers.emplace_back([&] {
      auto client = server.Client();
      for (int i = 0; i < kRunsEach; ++i) {
        auto r = client->Post("/api/runs", body, "application/json");
        if (!r) fail("POST: no answer");
        else if (r->status != 201) fail("POST " + std::to_string(r->status) + ": " + r->body);
      }
    });
  }
  for (auto& t : writers) t.join();
  const int64_t wal_during = wal_max.load();
  stop = true;
  for (auto& t : readers) t.join();
  sampler.join();

  for (const std::string& f : failures) ADD_FAILURE() << f;
  EXPECT_TRUE(failures.empty());
  EXPECT_GT(reads.load(), 0);
  const db::WriteQueueStats stats = server.context().db.write_stats();
  EXPECT_EQ(stats.jobs, kWriters * kRunsEach);
  EXPECT_LT(stats.max_wait_ms, options.db_options.busy_timeout_ms) << "a write waited past the busy timeout";
  // The bound: wal_limit, plus the batch committed before the checkpoint that
  // brings it back. A batch closes once it holds batch_bytes of encoded
  // series; its pages are more (page tails, the b-tree and index pages it
  // touches, the last run that crossed the mark): measured up to 1.6x.
  const int64_t bound = kWalLimit + 2 * static_cast<int64_t>(kBatchBytes);
  EXPECT_LE(wal_during, bound) << "batches " << stats.batches << ", truncates " << stats.truncate_checkpoints
                               << ", skipped " << stats.truncate_skipped;
  EXPECT_LE(FileBytes(wal), bound);
  std::printf("[ stats    ] %lld batches for %lld runs, WAL max %lld bytes (bound %lld), longest write %.0f ms, "
              "%d list reads\n",
              static_cast<long long>(stats.batches), static_cast<long long>(stats.jobs),
              static_cast<long long>(wal_during), static_cast<long long>(bound), stats.max_wait_ms, reads.load());

  db::Database check(server.db_path());
  EXPECT_EQ(check.connection().QueryText("PRAGMA integrity_check"), "ok");
  EXPECT_EQ(check.connection().QueryInt("SELECT count(*) FROM runs"), kWriters * kRunsEach);
  EXPECT_EQ(check.connection().QueryInt("SELECT count(*) FROM run_series"), kWriters * kRunsEach * 41);
  EXPECT_EQ(check.connection().QueryInt("SELECT count(*) FROM run_tags WHERE tag = 'load'"), kWriters * kRunsEach);
  EXPECT_EQ(check.connection().QueryInt("SELECT count(*) FROM run_series WHERE samples != 1001"), 0);
}

TEST(ConcurrentWrites, CompareRunsAndATuningJobAllWriteThroughTheOneWriter) {
  constexpr int kRunWriters = 16, kRunsEach = 4;
  constexpr int kCompareWriters = 4, kComparesEach = 3, kControllers = 3;
  constexpr int kEvaluations = 40;
  ServerOptions options;
  options.db_options.wal_limit_bytes = kWalLimit;
  options.db_options.batch_bytes = kBatchBytes;
  TestServer server(options);
  const std::string run_body =
      json{{"scenario", "calm"}, {"controller", "tlc"}, {"overrides", {{"T", 10.0}}}, {"tags", {"load"}}}.dump();
  const std::string compare_body = json{{"scenario", "paper-case1"},
                                        {"controllers", {"tlc", "pid", "adsmc"}},
                                        {"overrides", {{"T", 10.0}}},
                                        {"tags", {"cmp"}}}
                                       .dump();
  // Evaluations are quick (5 s of pid), so the job writes often while the others write.
  const json tuning = {{"controller", "pid"},
                       {"scenarios", {{{"base", "calm"}, {"T", 5.0}}}},
                       {"parameters", {{{"name", "kp_1"}, {"min", 1.0}, {"max", 200.0}},
                                       {{"name", "kd_1"}, {"min", 1.0}, {"max", 200.0}}}},
                       {"algorithm", "LN_BOBYQA"},
                       {"max_evals", kEvaluations},
                       {"seed", 3},
                       {"label", "beside"}};

  WalSampler wal(server.db_path() + "-wal");
  std::mutex failures_mutex;
  std::vector<std::string> failures;
  const auto fail = [&](const std::string& what) {
    std::lock_guard<std::mutex> lock(failures_mutex);
    failures.push_back(what);
  };
  auto started = server.Client()->Post("/api/tunings", tuning.dump(), "application/json");
  ASSERT_TRUE(started);
  ASSERT_EQ(started->status, 202) << started->body;
  const int64_t job_id = ParseJson(started->body)["id"].get<int64_t>();

  std::vector<std::thread> clients;
  for (int w = 0; w < kRunWriters; ++w) {
    clients.emplace_back([&] {
      auto client = server.Client();
      for (int i = 0; i < kRunsEach; ++i) {
        auto r = client->Post("/api/runs", run_body, "application/json");
        if (!r) fail("POST /api/runs: no answer");
        else if (r->status != 201) fail("POST /api/runs " + std::to_string(r->status) + ": " + r->body);
      }
    });
  }
  for (int w = 0; w < kCompareWriters; ++w) {
    clients.emplace_back([&] {
      auto client = server.Client();
      for (int i = 0; i < kComparesEach; ++i) {
        auto r = client->Post("/api/compare", compare_body, "application/json");
        if (!r) fail("POST /api/compare: no answer");
        else if (r->status != 201) fail("POST /api/compare " + std::to_string(r->status) + ": " + r->body);
        else if (ParseJson(r->body)["table"].size() != kControllers) fail("a comparison without its 3 runs: " + r->body);
      }
    });
  }
  for (auto& t : clients) t.join();
  // The job goes on after the others: wait for its end (bounded).
  json job;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  for (;;) {
    job = ParseJson(server.Client()->Get(("/api/tunings/" + std::to_string(job_id)).c_str())->body);
    if (job["status"] != "queued" && job["status"] != "running") break;
    ASSERT_LT(std::chrono::steady_clock::now(), deadline) << "the tuning job did not finish";
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const int64_t wal_during = wal.Stop();

  for (const std::string& f : failures) ADD_FAILURE() << f;
  EXPECT_TRUE(failures.empty());
  EXPECT_EQ(job["status"], "done") << job.dump();
  const int64_t evaluations = job["evaluations"].get<int64_t>();  // BOBYQA may converge before its budget
  EXPECT_GT(evaluations, 5);
  EXPECT_LE(evaluations, kEvaluations);
  ASSERT_EQ(job["result"]["best_runs"].size(), 1u);

  // Every write went through the queue: the runs, each comparison (one job
  // for its runs and its row), and the tuning job's row, statuses, baseline,
  // each evaluation, its best runs and its result. Written on connections of
  // their own (as before), the queue would have seen only the POST /api/runs.
  const db::WriteQueueStats stats = server.context().db.write_stats();
  const int64_t posted_runs = kRunWriters * kRunsEach, compares = kCompareWriters * kComparesEach;
  const int64_t job_writes = 1 /*row*/ + 1 /*running*/ + 1 /*baseline*/ + evaluations + 1 /*best runs*/ +
                             1 /*result*/ + 1 /*done*/;
  EXPECT_EQ(stats.jobs, posted_runs + compares + job_writes);
  EXPECT_LT(stats.max_wait_ms, options.db_options.busy_timeout_ms) << "a write waited past the busy timeout";
  const int64_t bound = kWalLimit + 2 * static_cast<int64_t>(kBatchBytes);
  EXPECT_LE(wal_during, bound) << "batches " << stats.batches << ", truncates " << stats.truncate_checkpoints
                               << ", skipped " << stats.truncate_skipped;
  std::printf("[ stats    ] %lld batches for %lld writes, WAL max %lld bytes (bound %lld), longest write %.0f ms\n",
              static_cast<long long>(stats.batches), static_cast<long long>(stats.jobs),
              static_cast<long long>(wal_during), static_cast<long long>(bound), stats.max_wait_ms);

  db::Database check(server.db_path());
  db::Connection& c = check.connection();
  EXPECT_EQ(c.QueryText("PRAGMA integrity_check"), "ok");
  EXPECT_EQ(c.QueryInt("SELECT count(*) FROM runs WHERE id IN (SELECT run_id FROM run_tags WHERE tag = 'load')"),
            posted_runs);
  EXPECT_EQ(c.QueryInt("SELECT count(*) FROM runs WHERE id IN (SELECT run_id FROM run_tags WHERE tag = 'cmp')"),
            compares * kControllers);
  EXPECT_EQ(c.QueryInt("SELECT count(*) FROM comparisons"), compares);
  EXPECT_EQ(c.QueryInt("SELECT count(*) FROM evaluations WHERE job_id = " + std::to_string(job_id)), evaluations);
  EXPECT_EQ(c.QueryInt("SELECT count(*) FROM runs"), posted_runs + compares * kControllers + 1);
  EXPECT_EQ(c.QueryInt("SELECT count(*) FROM run_series"), (posted_runs + compares * kControllers + 1) * 41);
}

}  // namespace
}  // namespace vt::testing
