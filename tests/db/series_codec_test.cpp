// Compressed series: lossless means bit-exact (NaN payloads, -0, infinities,
// subnormals, random bit patterns, every block boundary); float32 is the
// nearest float32 of each value with "t" kept exact; old raw rows keep
// reading; a damaged blob is an SQLITE_CORRUPT error, never a crash or a
// wrong answer.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "db/series_codec.h"
#include "db/series_stream.h"
#include "test_support.h"

namespace {

using vt_test::TempDir;

bool BitEqual(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * 8) == 0);
}

std::vector<double> Awkward(size_t n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  const double specials[] = {0.0, -0.0, std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::denorm_min(),
                             std::bit_cast<double>(uint64_t{0x7ff8dead0000beefULL}),  // a NaN with a payload
                             std::numeric_limits<double>::max(), -std::numeric_limits<double>::lowest()};
  std::vector<double> v(n);
  for (size_t i = 0; i < n; ++i) {
    switch (rng() % 4) {
      case 0: v[i] = specials[rng() % 8]; break;
      case 1: v[i] = std::bit_cast<double>(rng()); break;  // any bit pattern
      default: v[i] = std::sin(static_cast<double>(i) * 1e-3) * 40.0; break;  // a smooth signal
    }
  }
  return v;
}

TEST(SeriesCodec, LosslessIsBitExactAtEveryBlockBoundary) {
  for (size_t n : {size_t{0}, size_t{1}, size_t{8191}, size_t{8192}, size_t{8193}, size_t{30001}}) {
    const std::vector<double> v = Awkward(n, n + 1);
    const auto blob = db::EncodeChannel(v, db::SeriesEncoding::kZstdFloat64);
    EXPECT_TRUE(BitEqual(db::DecodeChannel(blob, static_cast<int64_t>(n), db::SeriesEncoding::kZstdFloat64), v))
        << n << " samples";
  }
}

// The stored planes, decompressed with zstd alone, are the documented layout
// (byte j of the i-th wrapping difference at j * count + i), whatever the
// encoder does to get there faster: files written before stay readable and
// files written now read with the format's description.
TEST(SeriesCodec, StoredPlanesAreTheDocumentedDeltaByteShuffle) {
  for (size_t n : {size_t{1}, size_t{7}, size_t{8}, size_t{13}, size_t{8192}, size_t{8195}}) {
    const std::vector<double> v = Awkward(n, 7 * n);
    const auto blob = db::EncodeChannel(v, db::SeriesEncoding::kZstdFloat64);
    ASSERT_GE(blob.size(), 28u);
    const size_t count = std::min<size_t>(n, db::kBlockSamples);
    const size_t blocks = (n + db::kBlockSamples - 1) / db::kBlockSamples;
    const size_t first_block_at = 24 + 4 * blocks;
    const uint32_t first_block_bytes = blob[24] | blob[25] << 8 | blob[26] << 16 | uint32_t{blob[27]} << 24;
    std::vector<uint8_t> planes(count * 8);
    const size_t got = ZSTD_decompress(planes.data(), planes.size(), blob.data() + first_block_at, first_block_bytes);
    ASSERT_EQ(got, planes.size()) << n << " samples";
    uint64_t prev = 0;
    size_t wrong = 0;
    for (size_t i = 0; i < count; ++i) {
      const uint64_t x = std::bit_cast<uint64_t>(v[i]), d = x - prev;
      prev = x;
      for (size_t j = 0; j < 8; ++j) wrong += planes[j * count + i] != static_cast<uint8_t>(d >> (8 * j));
    }
    EXPECT_EQ(wrong, 0u) << n << " samples";
  }
}

TEST(SeriesCodec, ConstantAndRampChannelsShrinkToAFewBytesPerBlock) {
  // A saturated input is constant; a time channel of integers is a ramp whose
  // integer deltas repeat: both are mostly zero planes after delta + shuffle.
  std::vector<double> constant(30001, -10.0), ramp(30001);
  for (size_t i = 0; i < ramp.size(); ++i) ramp[i] = static_cast<double>(i);
  for (const auto* v : {&constant, &ramp}) {
    const auto blob = db::EncodeChannel(*v, db::SeriesEncoding::kZstdFloat64);
    EXPECT_LT(blob.size(), v->size() * 8 / 50);
    EXPECT_TRUE(BitEqual(db::DecodeChannel(blob, 30001, db::SeriesEncoding::kZstdFloat64), *v));
  }
}

TEST(SeriesCodec, Float32IsTheNearestFloat32OfEachValue) {
  const std::vector<double> v = Awkward(20000, 7);
  const auto blob = db::EncodeChannel(v, db::SeriesEncoding::kZstdFloat32);
  const auto back = db::DecodeChannel(blob, 20000, db::SeriesEncoding::kZstdFloat32);
  ASSERT_EQ(back.size(), v.size());
  for (size_t i = 0; i < v.size(); ++i) {
    const double want = static_cast<double>(static_cast<float>(v[i]));
    if (std::isnan(want)) EXPECT_TRUE(std::isnan(back[i])) << i;
    else EXPECT_EQ(back[i], want) << i;
  }
}

TEST(SeriesCodec, DamagedBlobsAreCorruptErrors) {
  const std::vector<double> v = Awkward(20000, 3);
  const auto good = db::EncodeChannel(v, db::SeriesEncoding::kZstdFloat64);
  const auto corrupt = [](std::vector<uint8_t> blob, int64_t samples) {
    try {
      (void)db::DecodeChannel(blob, samples, db::SeriesEncoding::kZstdFloat64);
      return false;
    } catch (const db::Error& e) {
      return (e.code() & 0xff) == SQLITE_CORRUPT;
    }
  };
  EXPECT_TRUE(corrupt(good, 19999));                                                   // the row's count disagrees
  EXPECT_TRUE(corrupt(std::vector<uint8_t>(good.begin(), good.begin() + 10), 20000));  // shorter than the header
  EXPECT_TRUE(corrupt(std::vector<uint8_t>(good.begin(), good.end() - 1), 20000));     // truncated
  auto longer = good;
  longer.push_back(0);
  EXPECT_TRUE(corrupt(longer, 20000));
  auto table = good;
  table[24] ^= 0x40;  // the first block's size
  EXPECT_TRUE(corrupt(table, 20000));
  auto magic = good;
  magic[0] = 'X';
  EXPECT_TRUE(corrupt(magic, 20000));
  auto count = good;
  count[20] = 0xff;  // a block count far beyond the blob
  EXPECT_TRUE(corrupt(count, 20000));
  // A flipped byte inside a compressed block: refused, or decoded to the
  // right length; never out of bounds (ASan and the fuzz target watch that).
  for (size_t at = 40; at < good.size(); at += good.size() / 50) {
    auto flipped = good;
    flipped[at] ^= 0x5a;
    try {
      EXPECT_EQ(db::DecodeChannel(flipped, 20000, db::SeriesEncoding::kZstdFloat64).size(), 20000u);
    } catch (const db::Error& e) {
      EXPECT_EQ(e.code() & 0xff, SQLITE_CORRUPT);
    }
  }
}

TEST(SeriesStorage, RunsAreStoredCompressedAndReadBackBitExact) {
  TempDir dir;
  db::Database database(dir.File("c.db"));
  std::vector<std::vector<double>> data = {Awkward(20000, 1), Awkward(20000, 2), Awkward(20000, 3)};
  for (size_t i = 0; i < data[0].size(); ++i) data[0][i] = static_cast<double>(i) * 0.5;  // "t", exact in binary
  db::NewRun run;
  run.scenario = "calm";
  run.controller = "pid";
  run.series.names = {"t", "a", "b"};
  for (const auto& d : data) run.series.channels.emplace_back(d);
  const int64_t lossless = database.InsertRun(run);
  run.series_encoding = db::SeriesEncoding::kZstdFloat32;
  const int64_t lossy = database.InsertRun(run);

  auto& c = database.connection();
  EXPECT_EQ(c.QueryInt("SELECT count(*) FROM run_series WHERE run_id = 1 AND encoding = 1"), 3);
  EXPECT_EQ(c.QueryInt("SELECT encoding FROM run_series WHERE run_id = 2 AND name = 't'"), 1);  // time stays exact
  EXPECT_EQ(c.QueryInt("SELECT count(*) FROM run_series WHERE run_id = 2 AND encoding = 2"), 2);

  const auto back = database.GetSeries(lossless);
  ASSERT_TRUE(back);
  for (size_t ch = 0; ch < 3; ++ch) EXPECT_TRUE(BitEqual(back->channels[ch], data[ch])) << ch;
  const auto f32 = database.GetSeries(lossy, {"a", "t"});
  ASSERT_TRUE(f32);
  EXPECT_TRUE(BitEqual(f32->channels[1], data[0]));
  for (size_t i = 0; i < data[1].size(); ++i) {
    const double want = static_cast<double>(static_cast<float>(data[1][i]));
    if (!std::isnan(want)) {
      ASSERT_EQ(f32->channels[0][i], want) << i;
    }
  }

  // Streamed piece by piece across block boundaries, and windowed.
  auto stream = db::SeriesStream::Open(database, lossless, {"b"});
  ASSERT_TRUE(stream);
  std::vector<double> piece(1000);
  for (size_t at = 7500; at < 9500; at += piece.size()) {
    stream->Read(0, at, piece);
    EXPECT_EQ(std::memcmp(piece.data(), data[2].data() + at, piece.size() * 8), 0) << at;
  }
  EXPECT_EQ(stream->Window({4095.0, 4100.0}), (std::pair<size_t, size_t>{8190, 8201}));
  stream.reset();
  const auto dec = database.GetSeriesDecimated(lossless, {"a"}, 200, db::TimeWindow{10.0, 150.0});
  ASSERT_TRUE(dec);
  EXPECT_TRUE(dec->decimated);
  EXPECT_EQ(dec->channels[0].t.front(), data[0][20]);
  EXPECT_EQ(dec->channels[0].values.front(), data[1][20]);
}

TEST(SeriesStorage, ADamagedStoredBlobIsACorruptErrorNotACrash) {
  TempDir dir;
  db::Database database(dir.File("d.db"));
  auto s = vt_test::MakeSyntheticRun(5, 3, 20000);
  const int64_t id = database.InsertRun(s.run);
  database.connection().Exec("UPDATE run_series SET data = substr(data, 1, 100) WHERE name = 'c1'");
  try {
    (void)database.GetSeries(id);
    ADD_FAILURE() << "no error";
  } catch (const db::Error& e) {
    EXPECT_EQ(e.code() & 0xff, SQLITE_CORRUPT);
    EXPECT_NE(std::string(e.what()).find("c1"), std::string::npos) << e.what();
  }
  database.connection().Exec("UPDATE run_series SET encoding = 77 WHERE name = 'c2'");
  EXPECT_THROW((void)database.GetSeries(id, {"c2"}), db::Error);
  EXPECT_TRUE(database.GetSeries(id, {"t"}));  // the other channels still read
}

std::string ReadFixture(const std::string& name) {
  std::ifstream in(std::string(VT_DB_FIXTURES_DIR) + "/" + name);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(SeriesStorage, AFileOfTheRawFormatKeepsReadingAndTakesCompressedRunsBeside) {
  TempDir dir;
  const std::string path = dir.File("v3.db");
  {
    db::Connection raw(path, 1000);
    raw.Exec(ReadFixture("schema_v3.sql"));
    ASSERT_EQ(raw.QueryInt("PRAGMA user_version"), 3);
  }
  db::Database database(path);
  EXPECT_EQ(database.schema_version(), db::kSchemaVersion);
  EXPECT_EQ(database.connection().QueryInt("SELECT count(*) FROM run_series WHERE encoding = 0"), 41);
  const auto old = database.GetSeries(1);
  ASSERT_TRUE(old);
  ASSERT_EQ(old->names.size(), 41u);
  EXPECT_EQ(old->channels[0], (std::vector<double>{0.0, 0.01, 0.02, 0.03}));
  EXPECT_EQ(old->channels[1][0], 0.5);
  EXPECT_EQ(std::bit_cast<uint64_t>(old->channels[1][1]), 0x3fdfffd85bc0e7bcULL);  // the fixture's bytes
  const auto dec = database.GetSeriesDecimated(1, {"x"}, 2);
  ASSERT_TRUE(dec);
  EXPECT_EQ(dec->channels[0].values.front(), 0.5);

  auto s = vt_test::MakeSyntheticRun(4, 3, 9000);
  const int64_t id = database.InsertRun(s.run);
  EXPECT_EQ(id, 2);
  EXPECT_TRUE(BitEqual(database.GetSeries(id)->channels[2], s.data[2]));
  EXPECT_EQ(database.QuickCheck(), "ok");
}

}  // namespace
