// SeriesStream: a stored series read by sample range from one snapshot.
#include <gtest/gtest.h>

#include "db/errors.h"
#include "db/series_stream.h"
#include "test_support.h"

namespace {

using vt_test::TempDir;

TEST(SeriesStream, ReadsAnySampleRangeOfTheChannelsAskedFor) {
  TempDir dir;
  db::Database database(dir.File("stream.db"));
  auto s = vt_test::MakeSyntheticRun(2, 3, 30'001);
  const int64_t id = database.InsertRun(s.run);
  auto stream = db::SeriesStream::Open(database, id, {"c2", "c1"});
  ASSERT_TRUE(stream);
  EXPECT_EQ(stream->names(), (std::vector<std::string>{"c2", "c1"}));
  EXPECT_EQ(stream->samples(), 30'001u);
  std::vector<double> part(100);
  stream->Read(0, 29'901, part);
  for (size_t i = 0; i < part.size(); ++i) EXPECT_EQ(part[i], s.data[2][29'901 + i]);
  stream->ReadTime(5'000, part);
  for (size_t i = 0; i < part.size(); ++i) EXPECT_EQ(part[i], s.data[0][5'000 + i]);
  EXPECT_THROW(stream->Read(1, 30'000, part), db::Error);  // past the end
}

TEST(SeriesStream, AWindowIsTheSamplesInsideIt) {
  TempDir dir;
  db::Database database(dir.File("window.db"));
  auto s = vt_test::MakeSyntheticRun(2, 3, 30'001);
  const int64_t id = database.InsertRun(s.run);
  auto stream = db::SeriesStream::Open(database, id);
  const std::vector<double>& t = s.data[0];
  EXPECT_EQ(stream->Window({t[10'000], t[10'200]}), (std::pair<size_t, size_t>{10'000, 10'201}));
  EXPECT_EQ(stream->Window({t[10'000] + 1e-9, t[10'200] - 1e-9}), (std::pair<size_t, size_t>{10'001, 10'200}));
  EXPECT_EQ(stream->Window({1e9, 2e9}), (std::pair<size_t, size_t>{30'001, 30'001}));
  EXPECT_EQ(stream->Window({-5, -1}).second - stream->Window({-5, -1}).first, 0u);
}

TEST(SeriesStream, AMissingRunOrChannelIsSaidAndTheSnapshotOutlivesADelete) {
  TempDir dir;
  db::Database database(dir.File("snap.db"));
  auto s = vt_test::MakeSyntheticRun(2, 3, 1'000);
  const int64_t id = database.InsertRun(s.run);
  EXPECT_FALSE(db::SeriesStream::Open(database, id + 1));
  EXPECT_THROW(db::SeriesStream::Open(database, id, {"nope"}), db::FieldError);
  auto stream = db::SeriesStream::Open(database, id);
  // Another connection deletes the run while the stream is open: the stream
  // still reads its snapshot to the end.
  db::Database other(dir.File("snap.db"));
  EXPECT_TRUE(other.DeleteRun(id));
  std::vector<double> all(1'000);
  stream->Read(1, 0, all);
  EXPECT_EQ(all, s.data[1]);
  stream.reset();
  EXPECT_FALSE(db::SeriesStream::Open(database, id));
}

}  // namespace
