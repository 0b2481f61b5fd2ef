// One writer and four readers on their own connections: no SQLITE_BUSY
// reaches a caller and no reader ever sees part of a run.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <set>
#include <thread>

#include "test_support.h"

namespace {

using vt_test::TempDir;

constexpr size_t kChannels = 8;
constexpr size_t kSamples = 2000;

TEST(Concurrency, OneWriterFourReadersNoBusyErrorNoPartialRun) {
  TempDir dir;
  const std::string path = dir.File("shared.db");
  { db::Database create(path); }
  std::atomic<bool> stop{false};
  std::atomic<int> errors{0};
  std::atomic<long> runs_written{0}, runs_checked{0};
  std::string first_error;
  std::mutex error_mutex;
  auto fail = [&](const std::string& what) {
    std::lock_guard<std::mutex> lock(error_mutex);
    if (errors++ == 0) first_error = what;
  };

  std::thread writer([&] {
    try {
      db::Database database(path);
      std::vector<int64_t> ids;
      for (uint64_t seed = 1; !stop; ++seed) {
        auto s = vt_test::MakeSyntheticRun(seed, kChannels, kSamples);
        ids.push_back(database.InsertRun(s.run));
        ++runs_written;
        if (seed % 5 == 0) {  // deletes too, so readers race with both kinds of write
          database.DeleteRun(ids.front());
          ids.erase(ids.begin());
        }
      }
    } catch (const std::exception& e) {
      fail(std::string("writer: ") + e.what());
    }
  });
  std::vector<std::thread> readers;
  for (int r = 0; r < 4; ++r) {
    readers.emplace_back([&, r] {
      try {
        db::Database database(path);
        while (!stop) {
          db::RunQuery q;
          q.limit = 10;
          q.sort = r % 2 ? "-created" : "itae_sum";
          for (const db::RunRow& listed : database.ListRuns(q).items) {
            const auto series = database.GetSeries(listed.id);
            if (!series) continue;  // deleted since the listing: allowed
            if (series->names.size() != kChannels || series->samples() != kSamples) {
              fail("partial run " + std::to_string(listed.id));
              continue;
            }
            const uint64_t seed = std::stoull(listed.label);
            for (size_t c = 1; c < kChannels; ++c) {
              if (series->channels[c].back() != vt_test::SyntheticValue(seed, c, kSamples - 1) ||
                  series->channels[c].front() != vt_test::SyntheticValue(seed, c, 0)) {
                fail("wrong data in run " + std::to_string(listed.id));
              }
            }
            ++runs_checked;
          }
        }
      } catch (const std::exception& e) {
        fail(std::string("reader: ") + e.what());
      }
    });
  }
  std::this_thread::sleep_for(std::chrono::seconds(3));
  stop = true;
  writer.join();
  for (auto& t : readers) t.join();
  EXPECT_EQ(errors.load(), 0) << first_error;
  EXPECT_GT(runs_written.load(), 50);
  EXPECT_GT(runs_checked.load(), 200);
}

TEST(Concurrency, DatabasePoolGivesEachThreadItsOwnConnection) {
  TempDir dir;
  db::DatabasePool pool(dir.File("pool.db"));
  db::Database* main_db = &pool.Get();
  EXPECT_EQ(&pool.Get(), main_db);
  db::Database* other = nullptr;
  std::thread t([&] { other = &pool.Get(); });
  t.join();
  EXPECT_NE(other, main_db);
  EXPECT_NE(other->connection().handle(), main_db->connection().handle());
}

}  // namespace
