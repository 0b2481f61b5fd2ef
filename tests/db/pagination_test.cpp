// Keyset pagination: every run exactly once, also while runs are inserted.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "test_support.h"

namespace {

using vt_test::TempDir;

// A compact run: pagination does not depend on the series.
int64_t Insert(db::Database& d, uint64_t seed, int64_t created_ms) {
  auto s = vt_test::MakeSyntheticRun(seed, 2, 3);
  s.run.created_at_ms = created_ms;
  return d.InsertRun(s.run);
}

class Pagination : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    database_ = std::make_unique<db::Database>(dir_.File("pages.db"));
    db::Transaction tx(database_->connection());  // one transaction: fast set-up
    // Many equal created_at and ITAE values, so ties must be broken by id.
    for (uint64_t i = 0; i < 1000; ++i) ids_.push_back(Insert(*database_, i, 1'700'000'000'000 + int64_t(i / 7)));
    tx.Commit();
  }
  TempDir dir_;
  std::unique_ptr<db::Database> database_;
  std::vector<int64_t> ids_;
};

TEST_P(Pagination, PagesOf37YieldEveryRunExactlyOnce) {
  std::map<int64_t, int> seen;
  db::RunQuery q;
  q.sort = GetParam();
  q.limit = 37;
  int pages = 0;
  for (;; ++pages) {
    const auto page = database_->ListRuns(q);
    ASSERT_LE(page.items.size(), 37u);
    for (const auto& r : page.items) ++seen[r.id];
    if (page.next_cursor.empty()) break;
    q.cursor = page.next_cursor;
  }
  EXPECT_EQ(pages + 1, 28);  // ceil(1000 / 37)
  ASSERT_EQ(seen.size(), 1000u);
  for (int64_t id : ids_) EXPECT_EQ(seen[id], 1) << "run " << id;
}

TEST_P(Pagination, PagesOf37YieldEveryRunExactlyOnceWhileRunsAreInserted) {
  std::map<int64_t, int> seen;
  db::RunQuery q;
  q.sort = GetParam();
  q.limit = 37;
  uint64_t seed = 5000;
  std::set<int64_t> inserted;
  for (;;) {
    const auto page = database_->ListRuns(q);
    for (const auto& r : page.items) ++seen[r.id];
    // Between pages, new runs land before, inside and after the pages read so far.
    for (int k = 0; k < 5; ++k, ++seed) {
      inserted.insert(Insert(*database_, seed, 1'700'000'000'000 + int64_t((seed * 37) % 200)));
    }
    if (page.next_cursor.empty()) break;
    q.cursor = page.next_cursor;
  }
  for (int64_t id : ids_) EXPECT_EQ(seen[id], 1) << "run " << id;
  // New runs may or may not fall in the pages still to come, but never twice.
  for (const auto& [id, n] : seen) {
    EXPECT_EQ(n, 1) << "run " << id;
    EXPECT_TRUE(inserted.count(id) || std::find(ids_.begin(), ids_.end(), id) != ids_.end()) << id;
  }
}

TEST_P(Pagination, OrderIsTheSortKeyThenId) {
  db::RunQuery q;
  q.sort = GetParam();
  q.limit = 1000;
  const auto page = database_->ListRuns(q);
  ASSERT_EQ(page.items.size(), 1000u);
  const std::string sort = GetParam();
  const bool desc = sort[0] == '-';
  auto key = [&](const db::RunRow& r) {
    if (sort.find("created") != std::string::npos) return static_cast<double>(r.created_at_ms);
    if (sort.find("itae_sum") != std::string::npos) return r.itae_sum;
    if (sort.find("itae_x") != std::string::npos) return r.itae[0];
    return static_cast<double>(r.id);
  };
  for (size_t i = 1; i < page.items.size(); ++i) {
    const auto& a = page.items[i - 1];
    const auto& b = page.items[i];
    const bool ordered = desc ? (key(a) > key(b) || (key(a) == key(b) && a.id > b.id))
                              : (key(a) < key(b) || (key(a) == key(b) && a.id < b.id));
    ASSERT_TRUE(ordered) << "at " << i;
  }
  EXPECT_TRUE(page.next_cursor.empty());
}

INSTANTIATE_TEST_SUITE_P(Sorts, Pagination,
                         ::testing::Values("-created", "created", "itae_sum", "-itae_sum", "itae_x", "id"));

TEST(Filters, ScenarioControllerTagLabelAndCreatedRangeSelectTheMatchingRuns) {
  TempDir dir;
  db::Database database(dir.File("filters.db"));
  std::vector<int64_t> ids;
  for (uint64_t i = 0; i < 30; ++i) {
    auto s = vt_test::MakeSyntheticRun(i, 2, 3);
    s.run.created_at_ms = 1'000'000 + int64_t(i) * 1000;
    if (i % 4 == 0) s.run.tags = {"nightly"};
    ids.push_back(database.InsertRun(s.run));
  }
  auto count = [&](const std::map<std::string, std::string>& params) {
    auto q = db::RunQuery::FromParams(params);
    q.limit = 1000;
    return database.ListRuns(q).items.size();
  };
  EXPECT_EQ(count({{"scenario", "paper-case1"}}), 15u);          // odd seeds
  EXPECT_EQ(count({{"controller", "tlc"}}), 10u);                // seeds divisible by 3
  EXPECT_EQ(count({{"tag", "nightly"}}), 8u);                    // 0, 4, ..., 28
  EXPECT_EQ(count({{"label", "17"}}), 1u);
  EXPECT_EQ(count({{"created_after", "1005000"}, {"created_before", "1010000"}}), 5u);  // [from, to)
  EXPECT_EQ(count({{"scenario", "paper-case1"}, {"controller", "tlc"}}), 5u);            // 3, 9, 15, 21, 27
  EXPECT_EQ(database.CountRuns(db::RunQuery::FromParams({{"tag", "nightly"}}).filter), 8);
  EXPECT_EQ(count({{"created_after", "1970-01-01T00:16:45Z"}}), 30u - 5u);  // 1,005,000 ms
}

}  // namespace
