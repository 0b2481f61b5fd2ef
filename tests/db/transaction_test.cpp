// The RAII layer: a transaction rolls back unless committed; nesting uses
// savepoints; statements are cached by their SQL.
#include <gtest/gtest.h>

#include "test_support.h"

namespace {

using vt_test::TempDir;

TEST(Transaction, RollsBackUnlessCommitted) {
  TempDir dir;
  db::Database database(dir.File("tx.db"));
  auto s = vt_test::MakeSyntheticRun(1);
  {
    db::Transaction tx(database.connection());
    database.InsertRun(s.run);  // nested: a savepoint inside tx
    EXPECT_EQ(database.CountRuns(), 1);
  }
  EXPECT_EQ(database.CountRuns(), 0);
  {
    db::Transaction tx(database.connection());
    database.InsertRun(s.run);
    tx.Commit();
  }
  EXPECT_EQ(database.CountRuns(), 1);
}

TEST(Transaction, AFailedInnerWriteRollsBackOnlyItsSavepoint) {
  TempDir dir;
  db::Database database(dir.File("tx.db"));
  auto good = vt_test::MakeSyntheticRun(1);
  db::Transaction tx(database.connection());
  database.InsertRun(good.run);
  const int64_t job = database.CreateJob({});
  database.AppendEvaluation(job, {});
  EXPECT_THROW(database.AppendEvaluation(job, {}), db::Error);  // duplicate index 0
  tx.Commit();
  EXPECT_EQ(database.CountRuns(), 1);
  EXPECT_EQ(database.GetJob(job)->evaluations, 1);
}

TEST(Transaction, AComparisonAndItsRunsCommitTogetherOrNotAtAll) {
  TempDir dir;
  db::Database database(dir.File("tx.db"));
  auto a = vt_test::MakeSyntheticRun(1);
  auto b = vt_test::MakeSyntheticRun(2);
  try {
    db::Transaction tx(database.connection());
    const int64_t ia = database.InsertRun(a.run);
    database.InsertRun(b.run);
    database.InsertComparison("c", "{}", {ia, ia + 100});  // a missing run: throws before Commit
    tx.Commit();
  } catch (const db::FieldError&) {
  }
  EXPECT_EQ(database.CountRuns(), 0);
  EXPECT_TRUE(database.ListComparisons(10, "").items.empty());
}

TEST(Statements, AreCompiledOncePerSql) {
  TempDir dir;
  db::Database database(dir.File("tx.db"));
  auto& c = database.connection();
  sqlite3_stmt* first;
  {
    auto q = c.Prepare("SELECT count(*) FROM runs WHERE scenario = ?");
    first = q->handle();
    q->Bind(1, "x");
    ASSERT_TRUE(q->Step());
  }
  auto q = c.Prepare("SELECT count(*) FROM runs WHERE scenario = ?");
  EXPECT_EQ(q->handle(), first);
  // Returned reset with its bindings cleared.
  ASSERT_TRUE(q->Step());
  EXPECT_EQ(q->Int(0), 0);
  EXPECT_EQ(sqlite3_bind_parameter_count(q->handle()), 1);
}

TEST(Paths, FlagThenEnvironmentThenDefault) {
  unsetenv("VESSELTUNE_DB");
  EXPECT_EQ(db::ResolveDatabasePath(""), "./data/vesseltune.db");
  setenv("VESSELTUNE_DB", "/tmp/env.db", 1);
  EXPECT_EQ(db::ResolveDatabasePath(""), "/tmp/env.db");
  EXPECT_EQ(db::ResolveDatabasePath("/tmp/flag.db"), "/tmp/flag.db");
  unsetenv("VESSELTUNE_DB");
}

TEST(Time, IsoAndMillisecondsRoundTrip) {
  EXPECT_EQ(db::ParseTimeMs("1970-01-01T00:00:00Z", "t"), 0);
  EXPECT_EQ(db::ParseTimeMs("2026-12-14T19:00:00.250Z", "t"), 1'797'274'800'250);
  EXPECT_EQ(db::ParseTimeMs("2026-12-14T20:00:00+01:00", "t"), 1'797'274'800'000);
  EXPECT_EQ(db::ParseTimeMs("2026-12-14", "t"), 1'797'206'400'000);
  EXPECT_EQ(db::ParseTimeMs("1797274800250", "t"), 1'797'274'800'250);
  EXPECT_EQ(db::FormatTimeMs(1'797'274'800'250), "2026-12-14T19:00:00.250Z");
  EXPECT_THROW(db::ParseTimeMs("2026-12-14T19:00:00", "t"), db::FieldError);  // no zone
}

}  // namespace
