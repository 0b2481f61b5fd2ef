// Storing a comparison is all or nothing: a write that fails after the first
// run is in (or at the comparison row) leaves no run, no series and no
// comparison; the same store without the fault keeps everything.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "db/sqlite.h"
#include "server/store/study_storage.h"
#include "server/study/comparison.h"

namespace vt {
namespace {

class StudyStorage : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("vt-study-storage-" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string File() const { return (dir_ / "study.db").string(); }

  static std::vector<StudyRun> ThreeRuns() {
    Scenario s = FindScenario("calm");
    s.T = 2.0;
    std::vector<StudyJob> jobs;
    for (const char* name : {"pid", "backstepping", "open_loop"}) jobs.push_back({s, {name, {}, {}}});
    return RunStudy(jobs, {});
  }

  static int64_t Count(db::Database& database, const std::string& table) {
    return database.connection().QueryInt("SELECT count(*) FROM " + table);
  }

  static void ExpectEmpty(db::Database& database) {
    for (const char* table : {"runs", "run_tags", "run_series", "comparisons", "comparison_runs"}) {
      EXPECT_EQ(Count(database, table), 0) << table;
    }
  }

  std::filesystem::path dir_;
};

TEST_F(StudyStorage, AComparisonStoresItsRunsAndItsSpec) {
  db::Database database(File());
  const std::vector<StudyRun> runs = ThreeRuns();
  const StoredStudy stored = StoreComparison(database, runs, "label", {"a", "b"});
  ASSERT_EQ(stored.run_ids.size(), 3u);
  EXPECT_EQ(database.GetComparison(stored.comparison_id)->run_ids, stored.run_ids);
  const json spec = json::parse(database.GetComparison(stored.comparison_id)->spec_json);
  EXPECT_EQ(spec, ComparisonSpecJson(runs));
  EXPECT_EQ(spec["scenario"], "calm");
  EXPECT_EQ(database.GetRun(stored.run_ids[1])->tags, (std::vector<std::string>{"a", "b"}));
}

TEST_F(StudyStorage, AFailureAfterTheFirstRunStoresNothing) {
  db::Database database(File());
  // The second run's insert fails, the first one already written in the transaction.
  database.connection().Exec(
      "CREATE TRIGGER fail_second_run BEFORE INSERT ON runs WHEN (SELECT count(*) FROM runs) >= 1 "
      "BEGIN SELECT RAISE(ABORT, 'injected: the disk failed'); END");
  EXPECT_THROW(StoreComparison(database, ThreeRuns(), "label", {}), db::Error);
  ExpectEmpty(database);
  EXPECT_THROW(StoreStudy(database, ThreeRuns(), "reproduce"), db::Error);
  ExpectEmpty(database);

  database.connection().Exec("DROP TRIGGER fail_second_run");
  const StoredStudy stored = StoreComparison(database, ThreeRuns(), "label", {});
  EXPECT_EQ(Count(database, "runs"), 3);
  EXPECT_EQ(database.GetComparison(stored.comparison_id)->run_ids.size(), 3u);
}

TEST_F(StudyStorage, AFailureAtTheComparisonRowTakesTheRunsBack) {
  db::Database database(File());
  database.connection().Exec(
      "CREATE TRIGGER fail_comparison BEFORE INSERT ON comparisons "
      "BEGIN SELECT RAISE(ABORT, 'injected: the disk failed'); END");
  EXPECT_THROW(StoreComparison(database, ThreeRuns(), "label", {}), db::Error);
  ExpectEmpty(database);
}

}  // namespace
}  // namespace vt
