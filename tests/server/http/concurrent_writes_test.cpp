// 64 clients POSTing runs at once over loopback while others read: every POST
// is stored (no "database is locked"), no write waits past the busy timeout,
// the -wal file stays under its bound the whole time, and the file is intact
// with exactly the rows written.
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

}  // namespace
}  // namespace vt::testing
