// The API text stored beside each run (db/run_text.h) is byte for byte what
// formatting the stored row gives (RunApiText of GetRun), for a run's page, for
// every page of every listing order and filter, after new tags, after another
// writer changed a row, for runs stored without a format and for the runs of
// a version 5 file, which get their text when it is opened. On real SQLite files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "db/run_text.h"
#include "engine/controller_registry.h"
#include "engine/scenario.h"
#include "engine/simulator.h"
#include "server/store/run_storage.h"

namespace vt {
namespace {

class RunText : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("vt-run-text-" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string File(const std::string& name = "runs.db") const { return (dir_ / name).string(); }

  // A real simulation, stored as the server stores it.
  static int64_t Simulated(db::Database& database, const char* controller, double T, std::vector<std::string> tags,
                           const std::string& label) {
    Scenario s = FindScenario("calm");
    s.T = T;
    const ControllerConfig config{controller, {}, {}};
    auto c = MakeController(config, s);
    const SimResult result = Simulate(s, *c, {});
    return StoreSimulation(database, s, config, result, tags, label);
  }

  // Rows with what the storage must keep exact: ties, a diverged run, text
  // that is not JSON, bytes that are not UTF-8, placeholder lookalikes.
  static int64_t Synthetic(db::Database& database, int i) {
    db::NewRun run;
    run.created_at_ms = 1'797'000'000'000 + (i % 3) * 1000;  // ties on created
    run.label = i % 4 == 0 ? "\x01" : "run " + std::to_string(i);
    run.tags = i % 2 ? std::vector<std::string>{"odd", "t\"" + std::to_string(i)} : std::vector<std::string>{};
    run.scenario = "paper-case1";
    run.controller = i % 3 ? "pid" : "tlc";
    run.engine_version = "test";
    run.status = i == 5 ? "diverged" : "done";
    run.params_json = i == 6 ? "{not json" : json{{"k", 0.1 + i}, {"h1", 1e-4}}.dump();
    run.metrics_json = i == 7 ? "\xff\xfe" : json{{"steps", i}, {"diverged", i == 5}}.dump();
    run.scenario_json = json{{"name", "paper-case1"}, {"T", 0.1 * i}}.dump();
    run.itae = {0.1 * (i % 4), std::nan(""), 1.0 / 3.0};
    run.wall_ms = 0.25 * i;
    return database.InsertRun(run);
  }

  static std::string Column(db::Database& database, const char* column, int64_t id) {
    auto q = database.connection().Prepare(std::string("SELECT ") + column + " FROM runs WHERE id = ?");
    q->Bind(1, id);
    return q->Step() ? q->Text(0) : "(no row)";
  }

  // What GET /api/runs/{id} and the list sent before the text was stored.
  static void ExpectFormatted(db::Database& database, int64_t id) {
    const auto row = database.GetRun(id);
    ASSERT_TRUE(row) << id;
    EXPECT_EQ(database.GetRunText(id, false), RunApiText(*row, false)) << id;
    EXPECT_EQ(database.GetRunText(id, true), RunApiText(*row, true)) << id;
  }

  // Every page of the query, both ways, compared page by page.
  static int ExpectSameListing(db::Database& database, db::RunQuery query) {
    int pages = 0;
    for (;;) {
      const db::Page<db::RunRow> rows = database.ListRuns(query);
      std::string texts = "[";
      const std::string next_cursor = database.AppendRunTexts(query, texts);
      std::string joined = "[";
      for (size_t i = 0; i < rows.items.size(); ++i) joined += (i ? "," : "") + RunApiText(rows.items[i], false);
      EXPECT_EQ(texts, joined) << query.sort << " page " << pages;
      EXPECT_EQ(next_cursor, rows.next_cursor) << query.sort << " page " << pages;
      ++pages;
      if (rows.next_cursor.empty() || pages > 100) return pages;
      query.cursor = rows.next_cursor;
    }
  }

  std::filesystem::path dir_;
};

TEST_F(RunText, TheStoredTextsAreTheBytesFormattingTheStoredRowGives) {
  db::Database database(File(), WithRunText());
  std::vector<int64_t> ids = {Simulated(database, "pid", 0.5, {"nightly", "a"}, "baseline"),
                              Simulated(database, "tlc", 0.5, {}, "")};
  for (int i = 0; i < 8; ++i) ids.push_back(Synthetic(database, i));
  for (int64_t id : ids) {
    EXPECT_NE(Column(database, "api_item_json", id), "") << id;
    EXPECT_NE(Column(database, "api_detail_json", id), "") << id;
    ExpectFormatted(database, id);
  }
  // The stored text is what is read: the run's page straight from the column.
  EXPECT_EQ(database.GetRunText(ids[0], true), Column(database, "api_detail_json", ids[0]));
  EXPECT_EQ(database.GetRunText(ids[0], false), Column(database, "api_item_json", ids[0]));
  EXPECT_EQ(database.GetRunText(9999, true), std::nullopt);
  EXPECT_EQ(database.GetRunText(9999, false), std::nullopt);
  // A diverged run and non-JSON columns keep their presentation.
  const json diverged = json::parse(*database.GetRunText(ids[2 + 5], false));
  EXPECT_EQ(diverged["status"], "diverged");
  EXPECT_EQ(json::parse(*database.GetRunText(ids[2 + 6], false))["params"], "{not json");
}

TEST_F(RunText, EveryPageOfEveryOrderAndFilterIsTheListingFormatted) {
  db::Database database(File(), WithRunText());
  Simulated(database, "pid", 0.3, {"odd"}, "sim");
  for (int i = 0; i < 13; ++i) Synthetic(database, i);
  int pages = 0;
  for (const char* sort : {"-created", "created", "itae_sum", "-itae_sum", "itae_x", "-itae_y", "itae_psi", "id", "-id"}) {
    for (int limit : {1, 4, 50}) {
      db::RunQuery q;
      q.sort = sort;
      q.limit = limit;
      pages += ExpectSameListing(database, q);
      db::RunQuery tagged = q;
      tagged.filter.tag = "odd";
      pages += ExpectSameListing(database, tagged);
      db::RunQuery filtered = q;
      filtered.filter.controller = "pid";
      filtered.filter.status = "done";
      filtered.filter.created_from_ms = 1'797'000'001'000;
      pages += ExpectSameListing(database, filtered);
    }
  }
  EXPECT_GT(pages, 100);  // the cursors were followed, not only first pages
  db::RunQuery none;
  none.filter.label = "no such label";
  std::string empty;
  EXPECT_EQ(database.AppendRunTexts(none, empty), "");
  EXPECT_EQ(empty, "");
  // Bad queries are refused the same way.
  db::RunQuery bad;
  bad.sort = "name";
  EXPECT_THROW(database.AppendRunTexts(bad, empty), db::FieldError);
  bad.sort = "-created";
  bad.cursor = "itae_sum~1~2";
  EXPECT_THROW(database.AppendRunTexts(bad, empty), db::FieldError);
  bad.cursor = "";
  bad.limit = 0;
  EXPECT_THROW(database.AppendRunTexts(bad, empty), db::FieldError);
}

TEST_F(RunText, NewTagsRewriteTheText) {
  db::Database database(File(), WithRunText());
  const int64_t id = Simulated(database, "pid", 0.2, {"old"}, "");
  ASSERT_TRUE(database.SetRunTags(id, {"zeta", "alpha"}));
  EXPECT_EQ(json::parse(Column(database, "api_item_json", id))["tags"], (json{"alpha", "zeta"}));
  EXPECT_EQ(json::parse(Column(database, "api_detail_json", id))["tags"], (json{"alpha", "zeta"}));
  ExpectFormatted(database, id);
}

TEST_F(RunText, AnotherWritersChangeEmptiesTheTextAndTheRunIsFormattedWhenRead) {
  db::Database database(File(), WithRunText());
  const int64_t a = Simulated(database, "pid", 0.2, {"x"}, "a");
  const int64_t b = Simulated(database, "pid", 0.2, {}, "b");
  const int64_t c = Simulated(database, "pid", 0.2, {}, "c");
  db::Connection other(File(), 1000);
  other.Exec("UPDATE runs SET label = 'edited' WHERE id = " + std::to_string(a));
  other.Exec("INSERT INTO run_tags (run_id, tag) VALUES (" + std::to_string(b) + ", 'added')");
  EXPECT_EQ(Column(database, "api_item_json", a), "");
  EXPECT_EQ(Column(database, "api_detail_json", b), "");
  EXPECT_NE(Column(database, "api_item_json", c), "");
  EXPECT_EQ(json::parse(*database.GetRunText(a, true))["label"], "edited");
  EXPECT_EQ(json::parse(*database.GetRunText(b, false))["tags"], (json{"added"}));
  ExpectFormatted(database, a);
  ExpectFormatted(database, b);
  // A page with both kinds of rows, in order.
  db::RunQuery q;
  q.limit = 2;
  EXPECT_EQ(ExpectSameListing(database, q), 2);
  other.Exec("DELETE FROM run_tags WHERE run_id = " + std::to_string(b));
  EXPECT_EQ(json::parse(*database.GetRunText(b, false))["tags"], json::array());
  // The program's own write of the row stores the text again.
  ASSERT_TRUE(database.SetRunTags(a, {"back"}));
  EXPECT_NE(Column(database, "api_item_json", a), "");
  ExpectFormatted(database, a);
}

TEST_F(RunText, RunsStoredWithoutAFormatAreFormattedWhenReadAndFilledLater) {
  db::Database plain(File());  // a program that opens the file without the store layer's format
  const int64_t id = Simulated(plain, "pid", 0.2, {"t"}, "no text");
  EXPECT_EQ(Column(plain, "api_item_json", id), "");
  EXPECT_THROW(plain.GetRunText(id, false), std::logic_error);  // nothing to format with
  db::Database database(File(), WithRunText());
  ExpectFormatted(database, id);
  EXPECT_EQ(db::FillMissingRunTexts(database.connection(), &RunApiText), 1);
  EXPECT_NE(Column(database, "api_item_json", id), "");
  ExpectFormatted(database, id);
  EXPECT_EQ(db::FillMissingRunTexts(database.connection(), &RunApiText), 0);
}

TEST_F(RunText, AVersionFiveFileGetsEveryRunsTextWhenOpened) {
  const std::string path = File("v5.db");
  {
    std::ifstream in(std::string(VT_DB_FIXTURES_DIR) + "/schema_v5.sql");
    ASSERT_TRUE(in);
    std::stringstream sql;
    sql << in.rdbuf();
    db::Connection raw(path, 1000);
    raw.Exec(sql.str());
    ASSERT_EQ(raw.QueryInt("PRAGMA user_version"), 5);
  }
  db::Database database(path, WithRunText());
  EXPECT_EQ(database.schema_version(), 6);
  EXPECT_EQ(database.QuickCheck(), "ok");
  for (int64_t id : {1, 2}) {
    EXPECT_NE(Column(database, "api_item_json", id), "") << id;
    EXPECT_NE(Column(database, "api_detail_json", id), "") << id;
    ExpectFormatted(database, id);
  }
  const json first = json::parse(*database.GetRunText(1, true));
  EXPECT_EQ(first["label"], "old-format");
  EXPECT_EQ(first["tags"], (json{"b-second", "v5"}));
  EXPECT_EQ(first["scenario_spec"]["name"], "calm");
  EXPECT_EQ(first["links"]["self"], "/api/runs/1");
  EXPECT_EQ(database.GetSeries(1)->samples(), 4u);
  db::RunQuery q;
  EXPECT_EQ(ExpectSameListing(database, q), 1);
  // New runs continue the old ids and get their text as they are stored.
  EXPECT_EQ(Simulated(database, "pid", 0.1, {}, ""), 3);
  EXPECT_NE(Column(database, "api_item_json", 3), "");
}

}  // namespace
}  // namespace vt
