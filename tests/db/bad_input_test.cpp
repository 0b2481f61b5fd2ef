// Bad query input is an error naming the field; user strings are data, never SQL.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "test_support.h"

namespace {

using vt_test::TempDir;

std::string FieldOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const db::FieldError& e) {
    return e.field() + " | " + e.message();
  }
  return "no error";
}

TEST(BadInput, AnUnknownFilterFieldIsAnErrorNamingIt) {
  const std::string e = FieldOf([] { db::RunQuery::FromParams({{"colour", "red"}}); });
  EXPECT_EQ(e.substr(0, e.find(" | ")), "colour");
  EXPECT_EQ(FieldOf([] { db::JobQuery::FromParams({{"owner", "x"}}); }).substr(0, 5), "owner");
}

TEST(BadInput, AnUnknownSortFieldIsAnErrorNamingIt) {
  TempDir dir;
  db::Database database(dir.File("bad.db"));
  db::RunQuery q;
  q.sort = "-colour";
  const std::string e = FieldOf([&] { database.ListRuns(q); });
  EXPECT_EQ(e.substr(0, 4), "sort");
  EXPECT_NE(e.find("'colour'"), std::string::npos) << e;
  q.sort = "itae_sum; DROP TABLE runs";
  EXPECT_EQ(FieldOf([&] { database.ListRuns(q); }).substr(0, 4), "sort");
  EXPECT_EQ(database.CountRuns(), 0);  // the table is still there
}

TEST(BadInput, BadValuesNameTheirField) {
  EXPECT_EQ(FieldOf([] { db::RunQuery::FromParams({{"limit", "0"}}); }).substr(0, 5), "limit");
  EXPECT_EQ(FieldOf([] { db::RunQuery::FromParams({{"limit", "12x"}}); }).substr(0, 5), "limit");
  EXPECT_EQ(FieldOf([] { db::RunQuery::FromParams({{"limit", "100000"}}); }).substr(0, 5), "limit");
  EXPECT_EQ(FieldOf([] { db::RunQuery::FromParams({{"created_after", "yesterday"}}); }).substr(0, 13),
            "created_after");
  EXPECT_EQ(FieldOf([] { db::RunQuery::FromParams({{"created_before", "2026-13-01T00:00:00Z"}}); }).substr(0, 14),
            "created_before");
  EXPECT_EQ(FieldOf([] { db::JobQuery::FromParams({{"status", "sleeping"}}); }).substr(0, 6), "status");
}

TEST(BadInput, AMalformedOrForeignCursorIsAnErrorNamingTheCursor) {
  TempDir dir;
  db::Database database(dir.File("bad.db"));
  for (uint64_t i = 0; i < 3; ++i) {
    auto s = vt_test::MakeSyntheticRun(i, 1, 1);
    database.InsertRun(s.run);
  }
  db::RunQuery q;
  q.limit = 1;
  const std::string cursor = database.ListRuns(q).next_cursor;
  ASSERT_FALSE(cursor.empty());
  for (const std::string bad : {"garbage", "-created~x~1", "-created~1~", "-created~1~-4", "'; DROP TABLE runs; --"}) {
    q.cursor = bad;
    EXPECT_EQ(FieldOf([&] { database.ListRuns(q); }).substr(0, 6), "cursor") << bad;
  }
  q.cursor = cursor;
  q.sort = "itae_sum";  // a cursor of another order
  EXPECT_EQ(FieldOf([&] { database.ListRuns(q); }).substr(0, 6), "cursor");
  EXPECT_EQ(FieldOf([&] { database.ListJobs(db::JobQuery::FromParams({{"cursor", "nope"}})); }).substr(0, 6), "cursor");
  EXPECT_EQ(FieldOf([&] { database.ListEvaluations(1, 10, "index~3~999"); }).substr(0, 6), "cursor");
}

TEST(BadInput, AHostileTagIsStoredAndFoundAsData) {
  TempDir dir;
  db::Database database(dir.File("bad.db"));
  const std::string hostile = "'; DROP TABLE runs; --";
  auto s = vt_test::MakeSyntheticRun(1, 2, 10);
  s.run.tags = {hostile, "\"quoted\" and \\ back\nslash"};
  s.run.label = "Robert'); DROP TABLE runs;--";
  const int64_t id = database.InsertRun(s.run);
  auto other = vt_test::MakeSyntheticRun(2, 2, 10);
  database.InsertRun(other.run);

  const auto page = database.ListRuns(db::RunQuery::FromParams({{"tag", hostile}}));
  ASSERT_EQ(page.items.size(), 1u);
  EXPECT_EQ(page.items[0].id, id);
  EXPECT_EQ(page.items[0].label, s.run.label);
  EXPECT_NE(std::find(page.items[0].tags.begin(), page.items[0].tags.end(), hostile), page.items[0].tags.end());
  EXPECT_EQ(database.ListRuns(db::RunQuery::FromParams({{"label", s.run.label}})).items.size(), 1u);
  EXPECT_EQ(database.CountRuns(), 2);
  EXPECT_EQ(database.QuickCheck(), "ok");
}

TEST(BadInput, ANonFiniteObjectiveIsRefusedAndNothingIsCounted) {
  TempDir dir;
  db::Database database(dir.File("bad.db"));
  const int64_t job = database.CreateJob({});
  db::NewEvaluation e;
  e.objective = std::nan("");
  EXPECT_EQ(FieldOf([&] { database.AppendEvaluation(job, e); }).substr(0, 9), "objective");
  EXPECT_EQ(database.GetJob(job)->evaluations, 0);
  e.objective = 1.0;
  EXPECT_EQ(FieldOf([&] { database.AppendEvaluation(job + 1, e); }).substr(0, 6), "job_id");
}

TEST(BadInput, AComparisonOfAMissingRunNamesItAndStoresNothing) {
  TempDir dir;
  db::Database database(dir.File("bad.db"));
  auto s = vt_test::MakeSyntheticRun(1, 1, 1);
  const int64_t id = database.InsertRun(s.run);
  EXPECT_EQ(FieldOf([&] { database.InsertComparison("c", "{}", {id, id + 5}); }).substr(0, 10), "run_ids[1]");
  EXPECT_EQ(database.ListComparisons(10, "").items.size(), 0u);
}

}  // namespace
