// Min/max decimation keeps spikes, saturation and the ends of the series.
#include <gtest/gtest.h>

#include <algorithm>

#include "db/decimate.h"
#include "test_support.h"

namespace {

using vt_test::TempDir;

/// The indices the decimator keeps of a whole series, ascending.
std::vector<size_t> MinMaxIndices(std::span<const double> values, size_t max_points) {
  db::MinMaxDecimator d(values.size(), max_points);
  d.Add(values);
  d.Finish();
  return d.indices();
}

TEST(MinMaxDecimation, KeepsASingleSampleSpikeInEachDirection) {
  std::vector<double> v(30'001, 0.0);
  v[12'345] = 7.0;
  v[20'000] = -3.0;
  const auto keep = MinMaxIndices(v, 2000);
  EXPECT_LE(keep.size(), 2000u);
  EXPECT_TRUE(std::is_sorted(keep.begin(), keep.end()));
  EXPECT_NE(std::find(keep.begin(), keep.end(), 12'345u), keep.end());
  EXPECT_NE(std::find(keep.begin(), keep.end(), 20'000u), keep.end());
  EXPECT_EQ(keep.front(), 0u);
  EXPECT_EQ(keep.back(), 30'000u);
}

TEST(MinMaxDecimation, EveryBucketsExtremesSurviveSoTheEnvelopeIsExact) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-10, 10);
  std::vector<double> v(10'000);
  for (double& x : v) x = std::clamp(u(rng), -8.0, 8.0);  // saturated stretches
  const auto keep = MinMaxIndices(v, 500);
  double lo = 1e9, hi = -1e9;
  for (size_t i : keep) {
    lo = std::min(lo, v[i]);
    hi = std::max(hi, v[i]);
  }
  EXPECT_EQ(lo, *std::min_element(v.begin(), v.end()));
  EXPECT_EQ(hi, *std::max_element(v.begin(), v.end()));
  EXPECT_GT(keep.size(), 400u);  // the budget is used, not wasted
}

TEST(MinMaxDecimation, AShortSeriesIsKeptWhole) {
  std::vector<double> v = {3, 1, 2};
  EXPECT_EQ(MinMaxIndices(v, 2000), (std::vector<size_t>{0, 1, 2}));
  EXPECT_TRUE(MinMaxIndices({}, 10).empty());
}

TEST(MinMaxDecimation, StoredSeriesDecimatesEachChannelAgainstItsTime) {
  TempDir dir;
  db::Database database(dir.File("dec.db"));
  auto s = vt_test::MakeSyntheticRun(2, 3, 30'001);
  s.data[2][777] = 1e6;  // a spike in c2 only
  const int64_t id = database.InsertRun(s.run);
  const auto d = database.GetSeriesDecimated(id, {"c2"}, 2000);
  ASSERT_TRUE(d);
  EXPECT_TRUE(d->decimated);
  EXPECT_EQ(d->source_samples, 30'001u);
  ASSERT_EQ(d->channels.size(), 1u);
  const auto& c2 = d->channels[0];
  EXPECT_EQ(c2.name, "c2");
  ASSERT_EQ(c2.t.size(), c2.values.size());
  EXPECT_LE(c2.values.size(), 2000u);
  const auto at = std::find(c2.values.begin(), c2.values.end(), 1e6);
  ASSERT_NE(at, c2.values.end());
  EXPECT_DOUBLE_EQ(c2.t[at - c2.values.begin()], 7.77);  // t = 0.01 * 777
  const auto all = database.GetSeriesDecimated(id, {}, 2000);
  EXPECT_EQ(all->channels.size(), 3u);
  const auto whole = database.GetSeriesDecimated(id, {"c1"}, 100'000);
  EXPECT_FALSE(whole->decimated);
  EXPECT_EQ(whole->channels[0].values, s.data[1]);
  EXPECT_FALSE(database.GetSeriesDecimated(id + 1, {}, 10));
}

TEST(MinMaxDecimation, AWindowReadsOnlyItsSamples) {
  TempDir dir;
  db::Database database(dir.File("window.db"));
  auto s = vt_test::MakeSyntheticRun(2, 3, 30'001);
  const int64_t id = database.InsertRun(s.run);
  // 2 s of a 0.01 s series: 201 real samples, fewer than max_points, so kept whole.
  const std::vector<double>& t = s.data[0];
  const auto d = database.GetSeriesDecimated(id, {"c1"}, 2000, db::TimeWindow{t[10'000], t[10'200]});
  ASSERT_TRUE(d);
  EXPECT_FALSE(d->decimated);
  const auto& c1 = d->channels[0];
  ASSERT_EQ(c1.values.size(), 201u);
  EXPECT_EQ(c1.t.front(), t[10'000]);
  EXPECT_EQ(c1.t.back(), t[10'200]);
  for (size_t i = 0; i < c1.values.size(); ++i) EXPECT_EQ(c1.values[i], s.data[1][10'000 + i]);
  // A wider window is decimated within itself.
  const auto wide = database.GetSeriesDecimated(id, {"c1"}, 100, db::TimeWindow{t[5'000], t[15'000]});
  EXPECT_TRUE(wide->decimated);
  EXPECT_LE(wide->channels[0].values.size(), 100u);
  EXPECT_EQ(wide->channels[0].t.front(), t[5'000]);
  EXPECT_EQ(wide->channels[0].t.back(), t[15'000]);
  // An empty window gives empty channels, not an error.
  EXPECT_TRUE(database.GetSeriesDecimated(id, {"c1"}, 100, db::TimeWindow{500.0, 600.0})->channels[0].values.empty());
}

}  // namespace
