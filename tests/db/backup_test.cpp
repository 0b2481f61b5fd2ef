// db::Backup and db::Restore against real SQLite files: a backup taken while 8
// writers insert runs restores to a database that passes integrity_check and
// holds every run acknowledged before the backup began; bad inputs fail
// clearly and leave the target alone.
#include "db/backup.h"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "db/database.h"
#include "test_support.h"

namespace {

using vt_test::MakeSyntheticRun;
using vt_test::TempDir;

TEST(Backup, DuringEightWritersRestoresEveryRunAcknowledgedBeforeIt) {
  TempDir dir;
  const std::string live = dir.File("live.db");
  { db::Database create(live); }  // the schema, before the writers race to create it

  std::mutex mu;
  std::vector<int64_t> acknowledged;
  std::atomic<bool> stop{false};
  std::atomic<int> failures{0};
  // Opened here, one after another: eight opens at once would race for the
  // schema check's write lock; each is then used by one writer thread only.
  std::vector<std::unique_ptr<db::Database>> connections;
  for (int w = 0; w < 8; ++w) connections.push_back(std::make_unique<db::Database>(live));
  std::vector<std::thread> writers;
  for (int w = 0; w < 8; ++w) {
    writers.emplace_back([&, w] {
      db::Database& database = *connections[w];
      for (uint64_t seed = static_cast<uint64_t>(w) * 1'000'000; !stop; ++seed) {
        try {
          const auto run = MakeSyntheticRun(seed, 4, 200);
          const int64_t id = database.InsertRun(run.run);
          std::lock_guard<std::mutex> lock(mu);
          acknowledged.push_back(id);
        } catch (const std::exception&) {
          ++failures;
        }
      }
    });
  }
  auto count = [&] {
    std::lock_guard<std::mutex> lock(mu);
    return acknowledged.size();
  };
  while (count() < 200) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::vector<int64_t> before;
  {
    std::lock_guard<std::mutex> lock(mu);
    before = acknowledged;
  }
  const db::BackupResult r = db::Backup(live, dir.File("backup.db"));
  const size_t at_end = count();
  while (count() < at_end + 100) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  stop = true;
  for (auto& t : writers) t.join();
  EXPECT_EQ(failures, 0);
  EXPECT_GT(r.pages, 0);
  EXPECT_FALSE(std::filesystem::exists(dir.File("backup.db.partial")));

  const std::string restored = dir.File("restored.db");
  db::Restore(dir.File("backup.db"), restored);
  db::Database database(restored);
  EXPECT_EQ(database.connection().QueryText("PRAGMA integrity_check"), "ok");
  for (const int64_t id : before) {
    const auto row = database.GetRun(id);
    ASSERT_TRUE(row.has_value()) << "run " << id << " was acknowledged before the backup began";
    const auto series = database.GetSeries(id);
    ASSERT_TRUE(series.has_value());
    ASSERT_EQ(series->channels.size(), 4u);
    EXPECT_DOUBLE_EQ(series->channels[1].back(), vt_test::SyntheticValue(std::stoull(row->label), 1, 199));
  }
  // The writers went on during and after the backup: the copy is a snapshot, not the live file.
  const int64_t restored_runs = database.CountRuns();
  EXPECT_GE(restored_runs, static_cast<int64_t>(before.size()));
  EXPECT_LT(restored_runs, static_cast<int64_t>(count()));
}

TEST(Backup, AMissingSourceFailsAndWritesNothing) {
  TempDir dir;
  EXPECT_THROW(db::Backup(dir.File("missing.db"), dir.File("out.db")), db::Error);
  EXPECT_FALSE(std::filesystem::exists(dir.File("missing.db")));
  EXPECT_FALSE(std::filesystem::exists(dir.File("out.db")));
}

TEST(Restore, ADamagedBackupIsRefusedAndTheTargetKept) {
  TempDir dir;
  const std::string target = dir.File("target.db");
  int64_t id;
  {
    db::Database database(target);
    id = database.InsertRun(MakeSyntheticRun(7).run);
  }
  const std::string bad = dir.File("bad.db");
  std::ofstream(bad) << "this is not an SQLite database, just text of some length to look like one........";
  EXPECT_THROW(db::Restore(bad, target), db::Error);
  EXPECT_THROW(db::Restore(dir.File("missing.db"), target), db::Error);
  db::Database database(target);
  EXPECT_TRUE(database.GetRun(id).has_value());
}

TEST(Restore, ABackupFromANewerSchemaIsRefused) {
  TempDir dir;
  const std::string newer = dir.File("newer.db");
  {
    db::Database database(newer);
    database.connection().Exec("PRAGMA user_version=" + std::to_string(db::kSchemaVersion + 1));
  }
  EXPECT_THROW(db::Restore(newer, dir.File("target.db")), db::SchemaTooNewError);
}

TEST(Restore, ReplacesTheTargetsRuns) {
  TempDir dir;
  const std::string a = dir.File("a.db"), b = dir.File("b.db");
  int64_t kept;
  {
    db::Database database(a);
    kept = database.InsertRun(MakeSyntheticRun(1).run);
  }
  db::Backup(a, dir.File("a.backup"));
  {
    db::Database database(b);
    database.InsertRun(MakeSyntheticRun(2).run);
    database.InsertRun(MakeSyntheticRun(3).run);
  }
  db::Restore(dir.File("a.backup"), b);
  db::Database database(b);
  EXPECT_EQ(database.CountRuns(), 1);
  EXPECT_EQ(database.GetRun(kept)->label, "1");
}

// A backup with 4 KiB pages (a file from before the 64 KiB default, or made by
// the sqlite3 tool) into a database in WAL mode with 64 KiB pages: the backup
// API alone fails on that with SQLITE_READONLY.
TEST(Restore, ABackupWithAnotherPageSizeRestoresIntoAWalDatabase) {
  TempDir dir;
  const std::string old_file = dir.File("old.db"), target = dir.File("target.db");
  int64_t kept;
  {
    db::OpenOptions small;
    small.page_size = 4096;
    db::Database database(old_file, small);
    kept = database.InsertRun(MakeSyntheticRun(4).run);
    ASSERT_EQ(database.connection().QueryInt("PRAGMA page_size"), 4096);
  }
  {
    db::Database database(target);
    database.InsertRun(MakeSyntheticRun(5).run);
    database.InsertRun(MakeSyntheticRun(6).run);
    ASSERT_EQ(database.connection().QueryText("PRAGMA journal_mode"), "wal");
    ASSERT_EQ(database.connection().QueryInt("PRAGMA page_size"), db::OpenOptions{}.page_size);  // not the backup's 4096
  }
  db::Restore(old_file, target);
  db::Database database(target);
  EXPECT_EQ(database.CountRuns(), 1);
  EXPECT_EQ(database.GetRun(kept)->label, "4");
  EXPECT_EQ(database.QuickCheck(), "ok");
  EXPECT_EQ(database.connection().QueryText("PRAGMA journal_mode"), "wal");
}

// The server holds the file open: the restore refuses instead of writing under it.
TEST(Restore, RefusesADatabaseInUse) {
  TempDir dir;
  const std::string source = dir.File("source.db"), target = dir.File("target.db");
  {
    db::Database database(source);
    database.InsertRun(MakeSyntheticRun(8).run);
  }
  db::Database server(target);
  const int64_t id = server.InsertRun(MakeSyntheticRun(9).run);
  EXPECT_THROW(db::Restore(source, target), db::Error);
  EXPECT_TRUE(server.GetRun(id).has_value());
}

}  // namespace
