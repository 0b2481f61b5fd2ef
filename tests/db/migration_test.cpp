// Schema versions: an empty file and a version-1 file reach the current
// version with their data; a version-5 file gets the run text its opener
// passes in; a newer file is refused and left untouched.
#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <thread>
#include <sstream>

#include "test_support.h"

namespace {

using vt_test::TempDir;

std::string ReadFixture(const std::string& name) {
  std::ifstream in(std::string(VT_DB_FIXTURES_DIR) + "/" + name);
  EXPECT_TRUE(in) << name;
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> Tables(db::Connection& c) {
  auto q = c.Prepare("SELECT name FROM sqlite_schema WHERE type = 'table' AND name NOT LIKE 'sqlite_%' ORDER BY name");
  std::vector<std::string> names;
  while (q->Step()) names.push_back(q->Text(0));
  return names;
}

const std::vector<std::string> kCurrentTables = {"comparison_runs", "comparisons", "evaluations", "run_series",
                                                 "run_tags",        "runs",        "scenarios",  "tuning_jobs"};

TEST(Migration, AnEmptyFileGetsTheCurrentSchemaWithWalAndForeignKeys) {
  TempDir dir;
  db::Database database(dir.File("new.db"));
  EXPECT_EQ(database.schema_version(), db::kSchemaVersion);
  EXPECT_EQ(Tables(database.connection()), kCurrentTables);
  EXPECT_EQ(database.connection().QueryText("PRAGMA journal_mode"), "wal");
  EXPECT_EQ(database.connection().QueryInt("PRAGMA synchronous"), 1);  // NORMAL
  EXPECT_EQ(database.connection().QueryInt("PRAGMA foreign_keys"), 1);
  EXPECT_EQ(database.connection().QueryInt("PRAGMA page_size"), 16384);  // chosen by measurement with compressed series (docs/storage.md)
  EXPECT_EQ(database.connection().QueryInt("PRAGMA journal_size_limit"), db::OpenOptions{}.wal_limit_bytes);
  EXPECT_EQ(database.QuickCheck(), "ok");
}

TEST(Migration, ManyConnectionsOpeningANewFileAtOnceAllSucceed) {
  TempDir dir;
  const std::string path = dir.File("race.db");
  std::atomic<int> failures{0};
  std::vector<std::thread> threads;
  for (int i = 0; i < 8; ++i) {
    threads.emplace_back([&] {
      try {
        db::Database database(path);
        if (database.schema_version() != db::kSchemaVersion) ++failures;
      } catch (const std::exception& e) {
        ADD_FAILURE() << e.what();
        ++failures;
      }
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(failures.load(), 0);
  db::Database database(path);
  EXPECT_EQ(database.QuickCheck(), "ok");
}

TEST(Migration, TheDefaultPathsFolderIsCreated) {
  TempDir dir;
  db::Database database(dir.File("data/sub/vesseltune.db"));
  EXPECT_EQ(database.schema_version(), db::kSchemaVersion);
}

TEST(Migration, AVersionOneFileKeepsItsRunsSeriesTagsAndComparisons) {
  TempDir dir;
  const std::string path = dir.File("v1.db");
  {
    db::Connection raw(path, 1000);
    raw.Exec(ReadFixture("schema_v1.sql"));
    ASSERT_EQ(raw.QueryInt("PRAGMA user_version"), 1);
  }
  db::Database database(path);
  EXPECT_EQ(database.schema_version(), db::kSchemaVersion);
  EXPECT_EQ(Tables(database.connection()), kCurrentTables);
  EXPECT_EQ(database.connection().QueryText("PRAGMA foreign_key_check"), "");
  EXPECT_EQ(database.QuickCheck(), "ok");

  const auto run = database.GetRun(1);
  ASSERT_TRUE(run);
  EXPECT_EQ(run->controller, "pid");
  EXPECT_EQ(run->label, "");                   // new column, default
  EXPECT_EQ(run->channels, 2);                 // back-filled from the series
  EXPECT_EQ(database.GetRun(2)->channels, 0);  // a run stored without a series
  EXPECT_EQ(run->tags, (std::vector<std::string>{"baseline", "nightly"}));
  EXPECT_EQ(run->itae_sum, 144.47);
  const auto series = database.GetSeries(1);
  ASSERT_TRUE(series);
  EXPECT_EQ(series->names, (std::vector<std::string>{"t", "x"}));
  EXPECT_EQ(series->channels[0], (std::vector<double>{0.0, 0.01, 0.02}));
  EXPECT_EQ(series->channels[1], (std::vector<double>{1.5, -2.25, 3.125}));
  EXPECT_EQ(database.GetComparison(1)->run_ids, (std::vector<int64_t>{1, 2}));

  // The new tables work, and new runs continue the old ids.
  const int64_t job = database.CreateJob(vt_test::MakeJob("nightly"));
  EXPECT_EQ(database.GetJob(job)->status, db::JobStatus::kQueued);
  auto s = vt_test::MakeSyntheticRun(9);
  EXPECT_EQ(database.InsertRun(s.run), 3);
}

TEST(Migration, AVersionTwoFileKeepsItsJobsAndEvaluationsAndItsDeadJobIsRecovered) {
  TempDir dir;
  const std::string path = dir.File("v2.db");
  {
    db::Connection raw(path, 1000);
    raw.Exec(ReadFixture("schema_v2.sql"));
    ASSERT_EQ(raw.QueryInt("PRAGMA user_version"), 2);
  }
  db::Database database(path);
  EXPECT_EQ(database.schema_version(), db::kSchemaVersion);
  EXPECT_EQ(database.connection().QueryText("PRAGMA foreign_key_check"), "");
  EXPECT_EQ(database.GetRun(1)->label, "baseline pid");
  auto job = database.GetJob(1);
  ASSERT_TRUE(job);
  EXPECT_EQ(job->label, "nightly");
  EXPECT_EQ(job->status, db::JobStatus::kRunning);
  EXPECT_EQ(job->owner, "");  // written before owners were recorded
  EXPECT_EQ(job->evaluations, 2);
  EXPECT_EQ(job->best_objective, 4.5);
  const auto evals = database.AllEvaluations(1);
  ASSERT_EQ(evals.size(), 2u);
  EXPECT_EQ(evals[1].run_id, 2);
  // Its process is long gone: recovery interrupts it and keeps both evaluations.
  EXPECT_EQ(database.RecoverInterruptedJobs(), std::vector<int64_t>{1});
  job = database.GetJob(1);
  EXPECT_EQ(job->status, db::JobStatus::kInterrupted);
  EXPECT_EQ(job->evaluations, 2);
  EXPECT_EQ(database.AllEvaluations(1).size(), 2u);
}

TEST(Migration, ANewerFileIsAClearErrorAndIsNotChanged) {
  TempDir dir;
  const std::string path = dir.File("future.db");
  {
    db::Connection raw(path, 1000);
    raw.Exec("CREATE TABLE from_the_future (x); PRAGMA user_version = 99");
  }
  try {
    db::Database database(path);
    FAIL() << "opened a newer schema";
  } catch (const db::SchemaTooNewError& e) {
    EXPECT_EQ(e.found(), 99);
    EXPECT_EQ(e.known(), db::kSchemaVersion);
    EXPECT_NE(std::string(e.what()).find("newer"), std::string::npos);
  }
  db::Connection raw(path, 1000);
  EXPECT_EQ(raw.QueryInt("PRAGMA user_version"), 99);
  EXPECT_EQ(raw.QueryText("PRAGMA journal_mode"), "delete");
  EXPECT_EQ(Tables(raw), std::vector<std::string>{"from_the_future"});
}

// A format of this test alone: the version 6 migration stores what the program
// that opens the file passes in, in a binary that links no server code.
std::string LabelledText(const db::RunRow& run, bool include_scenario) {
  return (include_scenario ? "detail " : "item ") + std::to_string(run.id) + " " + run.label + " " +
         std::to_string(run.tags.size());
}

std::string TextColumn(db::Database& database, const char* column, int64_t id) {
  return database.connection().QueryText(std::string("SELECT ") + column + " FROM runs WHERE id = " +
                                         std::to_string(id));
}

TEST(Migration, VersionSixStoresTheRunTextTheOpenerPassesInAndNoneWithout) {
  TempDir dir;
  for (const std::string name : {"with.db", "without.db"}) {
    db::Connection raw(dir.File(name), 1000);
    raw.Exec(ReadFixture("schema_v5.sql"));
    ASSERT_EQ(raw.QueryInt("PRAGMA user_version"), 5);
  }
  db::OpenOptions options;
  options.run_text = &LabelledText;
  db::Database with(dir.File("with.db"), options);
  EXPECT_EQ(TextColumn(with, "api_item_json", 1), "item 1 old-format 2");
  EXPECT_EQ(TextColumn(with, "api_detail_json", 1), "detail 1 old-format 2");
  for (int64_t id : {1, 2}) {
    const auto row = with.GetRun(id);
    ASSERT_TRUE(row);
    EXPECT_EQ(with.GetRunText(id, false), LabelledText(*row, false)) << id;
    EXPECT_EQ(with.GetRunText(id, true), LabelledText(*row, true)) << id;
  }
  db::Database without(dir.File("without.db"));
  EXPECT_EQ(without.schema_version(), db::kSchemaVersion);
  EXPECT_EQ(TextColumn(without, "api_item_json", 1), "");
  EXPECT_EQ(TextColumn(without, "api_detail_json", 2), "");
  EXPECT_THROW(without.GetRunText(1, false), std::logic_error);
  // The same file opened later with a format reads with it (the row has no text to copy).
  db::Database later(dir.File("without.db"), options);
  EXPECT_EQ(later.GetRunText(1, true), LabelledText(*later.GetRun(1), true));
}

TEST(Migration, ReopeningACurrentFileChangesNothing) {
  TempDir dir;
  const std::string path = dir.File("again.db");
  int64_t id;
  {
    db::Database database(path);
    auto s = vt_test::MakeSyntheticRun(5);
    id = database.InsertRun(s.run);
  }
  db::Database database(path);
  EXPECT_TRUE(database.GetRun(id));
  EXPECT_EQ(database.schema_version(), db::kSchemaVersion);
}

}  // namespace
