// A series spooled block by block is stored byte for byte as the same series
// encoded whole, in the run's one transaction, and leaves no file behind.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>

#include "db/series_codec.h"
#include "db/series_spool.h"
#include "test_support.h"

namespace {

using vt_test::TempDir;

std::vector<double> Signal(size_t n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<double> v(n);
  for (size_t i = 0; i < n; ++i) {
    v[i] = rng() % 5 == 0 ? std::bit_cast<double>(rng()) : std::sin(static_cast<double>(i) * 1e-3) * 40.0;
  }
  return v;
}

// Appends `data` to the spool in blocks of kBlockSamples, as the simulator's chunks come.
void SpoolAll(db::SeriesSpool& spool, const std::vector<std::vector<double>>& data) {
  const size_t n = data[0].size();
  for (size_t at = 0; at < n; at += db::kBlockSamples) {
    std::vector<std::span<const double>> block;
    for (const auto& d : data) block.emplace_back(d.data() + at, std::min<size_t>(db::kBlockSamples, n - at));
    spool.Append(block);
  }
}

std::vector<uint8_t> StoredBlob(db::Database& database, int64_t run, const std::string& name) {
  auto q = database.connection().Prepare("SELECT data FROM run_series WHERE run_id = ? AND name = ?");
  q->Bind(1, run);
  q->Bind(2, name);
  EXPECT_TRUE(q->Step());
  const auto* bytes = static_cast<const uint8_t*>(sqlite3_column_blob(q->handle(), 0));
  return std::vector<uint8_t>(bytes, bytes + sqlite3_column_bytes(q->handle(), 0));
}

size_t FilesIn(const std::string& dir) {
  size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

TEST(SeriesSpool, StoresTheBytesOfTheSeriesEncodedWhole) {
  for (const db::SeriesEncoding encoding : {db::SeriesEncoding::kZstdFloat64, db::SeriesEncoding::kZstdFloat32}) {
    for (const size_t n : {size_t{1}, size_t{8191}, size_t{8192}, size_t{8193}, size_t{3 * 8192 + 17}}) {
      TempDir dir;
      db::Database database(dir.File("s.db"));
      const std::vector<std::string> names = {"t", "a", "b"};
      std::vector<std::vector<double>> data = {Signal(n, 1), Signal(n, 2), Signal(n, 3)};
      for (size_t i = 0; i < n; ++i) data[0][i] = static_cast<double>(i) * 0.01;

      db::NewRun whole;
      whole.series.names = names;
      for (const auto& d : data) whole.series.channels.emplace_back(d);
      whole.series_encoding = encoding;
      const int64_t whole_id = database.InsertRun(whole);

      const std::string spool_dir = dir.File("spool");
      std::filesystem::create_directory(spool_dir);
      db::SeriesSpool spool(names, encoding, spool_dir);
      SpoolAll(spool, data);
      EXPECT_EQ(FilesIn(spool_dir), 0u) << "the spill file is anonymous";
      EXPECT_EQ(spool.samples(), n);
      db::NewRun spooled;
      spooled.series_encoding = encoding;
      spooled.spooled = &spool;
      const int64_t spooled_id = database.InsertRun(spooled);

      const db::EncodedSeries expected = db::EncodeSeries(whole.series, encoding);
      for (size_t c = 0; c < names.size(); ++c) {
        EXPECT_EQ(StoredBlob(database, spooled_id, names[c]), expected.blobs[c]) << n << " " << names[c];
        EXPECT_EQ(StoredBlob(database, spooled_id, names[c]), StoredBlob(database, whole_id, names[c]));
        EXPECT_EQ(spool.blob_bytes(c), expected.blobs[c].size());
      }
      const auto run = database.GetRun(spooled_id);
      ASSERT_TRUE(run);
      EXPECT_EQ(run->samples, static_cast<int64_t>(n));
      EXPECT_EQ(run->channels, 3);
      const auto back = database.GetSeries(spooled_id, {"b"});
      ASSERT_TRUE(back);
      EXPECT_EQ(std::memcmp(back->channels[0].data(), database.GetSeries(whole_id, {"b"})->channels[0].data(), n * 8),
                0);
    }
  }
}

TEST(SeriesSpool, AFailedInsertLeavesNoRun) {
  TempDir dir;
  db::Database database(dir.File("s.db"));
  db::SeriesSpool spool({"t", "a"}, db::SeriesEncoding::kZstdFloat64, dir.File("."));
  SpoolAll(spool, {Signal(20000, 1), Signal(20000, 2)});
  db::NewRun run;
  run.spooled = &spool;
  run.series.names = {"t"};  // a series given as well: refused before anything is written
  const std::vector<double> t(3);
  run.series.channels.emplace_back(t);
  EXPECT_THROW(database.InsertRun(run), db::FieldError);
  EXPECT_EQ(database.connection().QueryInt("SELECT count(*) FROM runs"), 0);
  EXPECT_EQ(database.connection().QueryInt("SELECT count(*) FROM run_series"), 0);
}

TEST(SeriesSpool, BlocksOfTheWrongShapeAreRefused) {
  TempDir dir;
  db::SeriesSpool spool({"t", "a"}, db::SeriesEncoding::kZstdFloat64, dir.File("."));
  const std::vector<double> a(100), b(99), big(db::kBlockSamples + 1);
  std::vector<std::span<const double>> uneven = {a, b};
  EXPECT_THROW(spool.Append(uneven), db::Error);
  std::vector<std::span<const double>> one = {a};
  EXPECT_THROW(spool.Append(one), db::Error);
  std::vector<std::span<const double>> too_long = {big, big};
  EXPECT_THROW(spool.Append(too_long), db::Error);
  std::vector<std::span<const double>> short_block = {a, a};
  spool.Append(short_block);
  EXPECT_THROW(spool.Append(short_block), db::Error) << "nothing may follow a short (last) block";
}

}  // namespace
