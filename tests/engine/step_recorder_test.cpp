// A record streamed to a sink a chunk at a time holds the same samples, bit
// for bit, as the record kept whole, and the run's metrics are the same.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "engine/controller_registry.h"
#include "engine/simulator.h"
#include "engine/step_recorder.h"

namespace vt {
namespace {

// Keeps every chunk's samples, channel by channel, and the chunk sizes seen.
class CollectingSink : public RecordSink {
 public:
  void Write(const Record& chunk, size_t samples) override {
    sizes.push_back(samples);
    for (int c = 0; c < kChannelCount; ++c) {
      const auto from = chunk[static_cast<Channel>(c)].first(samples);
      channels[c].insert(channels[c].end(), from.begin(), from.end());
    }
  }
  std::vector<double> channels[kChannelCount];
  std::vector<size_t> sizes;
};

void ExpectSameRecord(const Record& whole, const CollectingSink& sink) {
  for (int c = 0; c < kChannelCount; ++c) {
    const auto want = whole[static_cast<Channel>(c)];
    ASSERT_EQ(sink.channels[c].size(), want.size()) << ChannelNames()[c];
    EXPECT_EQ(std::memcmp(sink.channels[c].data(), want.data(), want.size() * sizeof(double)), 0)
        << ChannelNames()[c];
  }
}

SimResult SimulateWith(const std::string& controller, const Scenario& s, const SimOptions& options) {
  auto ctl = MakeController({controller, {}, {}});
  return Simulate(s, *ctl, options);
}

TEST(StepRecorder, ChunksToASinkAreTheWholeRecordBitForBit) {
  Scenario s = FindScenario("paper-case2");
  s.T = (2.0 * kRecordChunkSamples + 100) * s.h;  // two whole chunks and a part
  for (const char* controller : {"pid", "tlc", "adsmc"}) {
    for (const int every : {1, 3}) {
      SimOptions whole;
      whole.record_every = every;
      const SimResult kept = SimulateWith(controller, s, whole);
      CollectingSink sink;
      SimOptions streamed = whole;
      streamed.sink = &sink;
      const SimResult spooled = SimulateWith(controller, s, streamed);
      EXPECT_EQ(spooled.record.samples, 0u) << "the sink has the record";
      ExpectSameRecord(kept.record, sink);
      EXPECT_EQ(std::memcmp(&spooled.metrics.itae, &kept.metrics.itae, sizeof kept.metrics.itae), 0) << controller;
      EXPECT_EQ(spooled.final_state, kept.final_state);
      for (size_t i = 0; i + 1 < sink.sizes.size(); ++i) EXPECT_EQ(sink.sizes[i], kRecordChunkSamples);
      EXPECT_GT(sink.sizes.size(), every == 1 ? 2u : 0u);
    }
  }
}

TEST(StepRecorder, AShortRunIsOneChunkAndARunWithoutRecordWritesNothing) {
  Scenario s = FindScenario("calm");
  s.T = 10.0;
  CollectingSink sink;
  SimOptions options;
  options.sink = &sink;
  const SimResult kept = SimulateWith("pid", s, SimOptions{});
  SimulateWith("pid", s, options);
  EXPECT_EQ(sink.sizes, std::vector<size_t>{kept.record.samples});
  ExpectSameRecord(kept.record, sink);
  CollectingSink none;
  options.sink = &none;
  options.record = false;
  SimulateWith("pid", s, options);
  EXPECT_TRUE(none.sizes.empty());
}

TEST(StepRecorder, RecordBytesIsOneChunkWithASink) {
  const size_t chunk = RecordBytes(1'000'000, true, 1, true);
  EXPECT_EQ(chunk, RecordStride(kRecordChunkSamples) * kChannelCount * sizeof(double));
  EXPECT_EQ(RecordBytes(100, true, 1, true), RecordBytes(100, true, 1, false));
  EXPECT_GT(RecordBytes(1'000'000, true, 1, false), 300u << 20);
  EXPECT_EQ(RecordBytes(1'000'000, false, 1, true), 0u);
}

}  // namespace
}  // namespace vt
