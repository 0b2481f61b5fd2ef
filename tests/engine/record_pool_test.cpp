// The record's memory: one block per run from the thread's pool, reused by the
// next run (no fresh pages to fault in), channels staggered by a cache line
// modulo the page, and a copy that owns its own block.
#include <gtest/gtest.h>

#include <cstdint>
#include <thread>
#include <vector>

#include "engine/controller_registry.h"
#include "engine/simulator.h"

namespace vt {
namespace {

SimResult FullRecordRun() {
  Scenario s = FindScenario("paper-case2");
  s.T = 60.0;
  auto ctl = MakeController({"pid", {}, {}});
  return Simulate(s, *ctl);
}

// Each on a thread of its own: its pool starts empty.
TEST(RecordPool, TheNextRunReusesTheReleasedBlock) {
  std::thread([] {
    const double* first = nullptr;
    {
      const SimResult r = FullRecordRun();
      first = r.record[kT].data();
    }
    EXPECT_EQ(ThisThreadRecordPool().blocks, 1u);
    const SimResult again = FullRecordRun();
    EXPECT_EQ(again.record[kT].data(), first);
    EXPECT_EQ(ThisThreadRecordPool().blocks, 0u);
    EXPECT_EQ(again.record.samples, 6001u);
    EXPECT_EQ(again.record[kT][6000], 60.0);
  }).join();
}

TEST(RecordPool, HoldsAtMostItsBoundPerThread) {
  std::thread([] {
    {
      std::vector<SimResult> runs;
      for (int i = 0; i < 5; ++i) runs.push_back(FullRecordRun());
    }
    EXPECT_EQ(ThisThreadRecordPool().blocks, kRecordPoolBlocks);
    EXPECT_LE(ThisThreadRecordPool().bytes, kRecordPoolBytes);
  }).join();
}

TEST(RecordPool, ABlockReleasedOnAnotherThreadJoinsThatThreadsPool) {
  SimResult r = FullRecordRun();
  size_t held = 99;
  std::thread([&] {
    { const SimResult moved = std::move(r); }
    held = ThisThreadRecordPool().blocks;
  }).join();
  EXPECT_EQ(held, 1u);
}

TEST(RecordPool, ChannelsAreStaggeredByACacheLineModuloThePage) {
  const SimResult r = FullRecordRun();
  EXPECT_EQ(r.record.stride() % 512, 8u);  // in doubles: a page is 512, a line 8
  for (int c = 0; c < kChannelCount; ++c) {
    const auto address = reinterpret_cast<std::uintptr_t>(r.record[static_cast<Channel>(c)].data());
    EXPECT_EQ(address % 4096, static_cast<std::uintptr_t>(c) * 64) << c;
  }
  // A small record is packed at cache-line granularity.
  EXPECT_EQ(RecordStride(10), 16u);
}

TEST(RecordPool, ACopyOwnsItsOwnBlockWithTheSameValues) {
  const SimResult r = FullRecordRun();
  const Record copy = r.record;
  ASSERT_EQ(copy.samples, r.record.samples);
  EXPECT_NE(copy[kX].data(), r.record[kX].data());
  for (int c = 0; c < kChannelCount; ++c) {
    const auto a = r.record[static_cast<Channel>(c)], b = copy[static_cast<Channel>(c)];
    ASSERT_TRUE(std::equal(a.begin(), a.end(), b.begin())) << c;
  }
}

}  // namespace
}  // namespace vt
