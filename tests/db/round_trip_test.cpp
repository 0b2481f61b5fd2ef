// A run and its series read back exactly as written.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "test_support.h"

namespace {

using vt_test::TempDir;

constexpr size_t kSamples = 30'001;  // 300 s at h = 0.01 plus t = 0
constexpr size_t kChannels = 41;     // the full vt::Record

// Values that a text round trip or a float conversion would damage.
std::vector<std::vector<double>> HardValues() {
  std::mt19937_64 rng(42);
  std::vector<std::vector<double>> data(kChannels, std::vector<double>(kSamples));
  for (size_t c = 0; c < kChannels; ++c) {
    for (size_t i = 0; i < kSamples; ++i) data[c][i] = std::bit_cast<double>(rng());  // any bit pattern, NaNs included
  }
  data[1][0] = -0.0;
  data[1][1] = std::numeric_limits<double>::denorm_min();
  data[1][2] = std::numeric_limits<double>::infinity();
  data[1][3] = std::bit_cast<double>(uint64_t{0x7ff8dead'beef0001});  // NaN with a payload
  data[1][4] = 0.1 + 0.2;
  return data;
}

TEST(RoundTrip, ThirtyThousandSampleSeriesIsBitIdenticalInEveryChannel) {
  TempDir dir;
  const auto data = HardValues();
  db::NewRun run;
  run.label = "round trip";
  run.tags = {"a", "b"};
  run.scenario = "paper-case1";
  run.scenario_json = R"({"name":"paper-case1"})";
  run.controller = "tlc";
  run.params_json = R"({"omega_11":1.5})";
  run.engine_version = "v0.1-3-gabc";
  run.status = "done";
  run.metrics_json = R"({"itae":[1,2,3]})";
  run.itae = {1.0, 2.0, 3.0};
  run.wall_ms = 12.5;
  run.created_at_ms = 1'765'000'000'123;
  for (size_t c = 0; c < kChannels; ++c) {
    run.series.names.push_back("ch" + std::to_string(c));
    run.series.channels.emplace_back(data[c]);
  }

  int64_t id;
  {
    db::Database database(dir.File("runs.db"));
    id = database.InsertRun(run);
  }
  db::Database database(dir.File("runs.db"));  // a fresh connection: nothing from a cache
  const auto row = database.GetRun(id);
  ASSERT_TRUE(row);
  EXPECT_EQ(row->label, "round trip");
  EXPECT_EQ(row->tags, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(row->scenario, "paper-case1");
  EXPECT_EQ(row->scenario_json, run.scenario_json);
  EXPECT_EQ(row->controller, "tlc");
  EXPECT_EQ(row->params_json, run.params_json);
  EXPECT_EQ(row->engine_version, "v0.1-3-gabc");
  EXPECT_EQ(row->status, "done");
  EXPECT_EQ(row->metrics_json, run.metrics_json);
  EXPECT_EQ(row->itae, (std::array<double, 3>{1.0, 2.0, 3.0}));
  EXPECT_EQ(row->itae_sum, 6.0);
  EXPECT_EQ(row->wall_ms, 12.5);
  EXPECT_EQ(row->created_at_ms, 1'765'000'000'123);
  EXPECT_EQ(row->samples, static_cast<int64_t>(kSamples));
  EXPECT_EQ(row->channels, static_cast<int64_t>(kChannels));

  const auto series = database.GetSeries(id);
  ASSERT_TRUE(series);
  ASSERT_EQ(series->names.size(), kChannels);
  ASSERT_EQ(series->samples(), kSamples);
  for (size_t c = 0; c < kChannels; ++c) {
    EXPECT_EQ(series->names[c], "ch" + std::to_string(c));
    ASSERT_EQ(series->channels[c].size(), kSamples);
    EXPECT_EQ(std::memcmp(series->channels[c].data(), data[c].data(), kSamples * sizeof(double)), 0)
        << "channel " << c << " differs";
  }
}

TEST(RoundTrip, SelectedChannelsComeInTheOrderAskedAndUnknownOnesAreNamed) {
  TempDir dir;
  db::Database database(dir.File("runs.db"));
  auto s = vt_test::MakeSyntheticRun(7, 4, 50);
  const int64_t id = database.InsertRun(s.run);
  const auto series = database.GetSeries(id, {"c3", "t"});
  ASSERT_TRUE(series);
  EXPECT_EQ(series->names, (std::vector<std::string>{"c3", "t"}));
  EXPECT_EQ(series->channels[0], s.data[3]);
  EXPECT_EQ(series->channels[1], s.data[0]);
  try {
    database.GetSeries(id, {"t", "nope"});
    FAIL() << "no error";
  } catch (const db::FieldError& e) {
    EXPECT_EQ(e.field(), "channels");
    EXPECT_NE(e.message().find("'nope'"), std::string::npos);
  }
  EXPECT_FALSE(database.GetSeries(id + 1));
}

TEST(RoundTrip, NonFiniteItaeOfADivergedRunSortsLastInsteadOfBecomingNull) {
  TempDir dir;
  db::Database database(dir.File("runs.db"));
  auto a = vt_test::MakeSyntheticRun(1);
  a.run.itae = {std::nan(""), 1.0, 1.0};
  a.run.status = "diverged";
  auto b = vt_test::MakeSyntheticRun(2);
  const int64_t ia = database.InsertRun(a.run);
  const int64_t ib = database.InsertRun(b.run);
  db::RunQuery q;
  q.sort = "itae_sum";
  const auto page = database.ListRuns(q);
  ASSERT_EQ(page.items.size(), 2u);
  EXPECT_EQ(page.items[0].id, ib);
  EXPECT_EQ(page.items[1].id, ia);
  EXPECT_TRUE(std::isinf(page.items[1].itae_sum));
}

TEST(RoundTrip, MismatchedSeriesIsRejectedAndNothingIsStored) {
  TempDir dir;
  db::Database database(dir.File("runs.db"));
  std::vector<double> a(10), b(9);
  db::NewRun run;
  run.scenario = "calm";
  run.controller = "pid";
  run.series.names = {"t", "x"};
  run.series.channels = {a, b};
  EXPECT_THROW(database.InsertRun(run), db::FieldError);
  run.series.channels = {a, a};
  run.series.names = {"t", "t"};
  EXPECT_THROW(database.InsertRun(run), db::FieldError);
  EXPECT_EQ(database.CountRuns(), 0);
}

TEST(DeleteRun, RemovesTheSeriesTagsAndComparisonMembershipAndUnlinksEvaluations) {
  TempDir dir;
  db::Database database(dir.File("runs.db"));
  auto s = vt_test::MakeSyntheticRun(3);
  s.run.tags = {"x"};
  const int64_t id = database.InsertRun(s.run);
  auto other = vt_test::MakeSyntheticRun(4);
  const int64_t keep = database.InsertRun(other.run);
  const int64_t cmp = database.InsertComparison("c", "{}", {id, keep});
  const int64_t job = database.CreateJob({});
  db::NewEvaluation e;
  e.run_id = id;
  database.AppendEvaluation(job, e);

  EXPECT_TRUE(database.DeleteRun(id));
  EXPECT_FALSE(database.DeleteRun(id));
  EXPECT_FALSE(database.GetRun(id));
  EXPECT_FALSE(database.GetSeries(id));
  auto& c = database.connection();
  EXPECT_EQ(c.QueryInt("SELECT count(*) FROM run_series WHERE run_id = " + std::to_string(id)), 0);
  EXPECT_EQ(c.QueryInt("SELECT count(*) FROM run_tags WHERE run_id = " + std::to_string(id)), 0);
  EXPECT_EQ(database.GetComparison(cmp)->run_ids, (std::vector<int64_t>{keep}));
  const auto evals = database.AllEvaluations(job);
  ASSERT_EQ(evals.size(), 1u);
  EXPECT_FALSE(evals[0].run_id);
  EXPECT_FALSE(database.GetJob(job)->best_run_id);
  EXPECT_TRUE(database.GetRun(keep));
}

}  // namespace
