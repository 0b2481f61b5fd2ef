// The work queue's messages: every field comes back bit for bit (the result of
// an MPI job must equal a local one), and malformed bytes are refused, never
// read past.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>

#include "server/mpi/wire.h"

namespace vt {
namespace {

uint64_t Bits(double v) { return std::bit_cast<uint64_t>(v); }

TEST(Wire, TaskRoundTripsBitForBit) {
  WireTask t;
  t.id = 0x0123456789abcdefULL;
  t.scenario = 4095;
  t.keep_records = true;
  t.params = {{"kp_1", 0.1 + 0.2}, {"tiny", std::numeric_limits<double>::denorm_min()}, {"neg0", -0.0},
              {"big", std::numeric_limits<double>::max()}, {"", 1.0}};
  const WireTask back = DecodeTask(EncodeTask(t));
  EXPECT_EQ(back.id, t.id);
  EXPECT_EQ(back.scenario, t.scenario);
  EXPECT_TRUE(back.keep_records);
  ASSERT_EQ(back.params.size(), t.params.size());
  for (const auto& [k, v] : t.params) EXPECT_EQ(Bits(back.params.at(k)), Bits(v)) << k;
}

WireAnswer SampleAnswer() {
  WireAnswer a;
  a.id = 77;
  Metrics& m = a.outcome.metrics;
  double v = 1.0 / 3.0;
  for (Axis3* axes : {&m.itae, &m.itae_vs_filtered, &m.iae, &m.ise, &m.max_error_after_settle, &m.control_energy,
                      &m.total_variation, &m.saturated_fraction}) {
    for (double& x : *axes) x = (v *= 1.7);
  }
  m.settle_time = 12.5;
  m.steps = 123456789;
  m.wall_ms = 3.25;
  m.diverged = true;
  m.diverged_at = 41.0000001;
  a.outcome.cost = 2e10 - 0.5;
  a.outcome.record.Allocate(3);
  for (int c = 0; c < kChannelCount; ++c) {
    std::span<double> channel = a.outcome.record.Mutable(static_cast<Channel>(c));
    for (size_t i = 0; i < 3; ++i) channel[i] = std::sin(static_cast<double>(c * 3 + i));
  }
  return a;
}

TEST(Wire, AnswerRoundTripsEveryMetricAndTheRecord) {
  const WireAnswer a = SampleAnswer();
  const WireAnswer b = DecodeAnswer(EncodeAnswer(a));
  EXPECT_EQ(b.id, a.id);
  EXPECT_EQ(b.status, WireAnswer::Status::kOk);
  EXPECT_EQ(Bits(b.outcome.cost), Bits(a.outcome.cost));
  const Metrics &x = a.outcome.metrics, &y = b.outcome.metrics;
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(Bits(y.itae[i]), Bits(x.itae[i]));
    EXPECT_EQ(Bits(y.itae_vs_filtered[i]), Bits(x.itae_vs_filtered[i]));
    EXPECT_EQ(Bits(y.iae[i]), Bits(x.iae[i]));
    EXPECT_EQ(Bits(y.ise[i]), Bits(x.ise[i]));
    EXPECT_EQ(Bits(y.max_error_after_settle[i]), Bits(x.max_error_after_settle[i]));
    EXPECT_EQ(Bits(y.control_energy[i]), Bits(x.control_energy[i]));
    EXPECT_EQ(Bits(y.total_variation[i]), Bits(x.total_variation[i]));
    EXPECT_EQ(Bits(y.saturated_fraction[i]), Bits(x.saturated_fraction[i]));
  }
  EXPECT_EQ(y.settle_time, x.settle_time);
  EXPECT_EQ(y.steps, x.steps);
  EXPECT_EQ(y.wall_ms, x.wall_ms);
  EXPECT_TRUE(y.diverged);
  EXPECT_EQ(Bits(y.diverged_at), Bits(x.diverged_at));
  EXPECT_EQ(b.outcome.record.samples, 3u);
  for (int c = 0; c < kChannelCount; ++c) {
    const std::span<const double> x = a.outcome.record[static_cast<Channel>(c)], y = b.outcome.record[static_cast<Channel>(c)];
    ASSERT_EQ(y.size(), x.size());
    for (size_t i = 0; i < x.size(); ++i) EXPECT_EQ(Bits(y[i]), Bits(x[i])) << ChannelNames()[c] << " " << i;
  }
}

TEST(Wire, NanDivergenceTimeKeepsItsBits) {
  WireAnswer a;
  a.outcome.metrics.diverged_at = std::numeric_limits<double>::quiet_NaN();  // the "never diverged" value
  const WireAnswer b = DecodeAnswer(EncodeAnswer(a));
  EXPECT_EQ(Bits(b.outcome.metrics.diverged_at), Bits(a.outcome.metrics.diverged_at));
  EXPECT_EQ(b.outcome.record.samples, 0u);
}

TEST(Wire, ErrorAnswerCarriesTheMessage) {
  WireAnswer a;
  a.id = 5;
  a.status = WireAnswer::Status::kError;
  a.error = "params.kp_1: must be positive";
  const WireAnswer b = DecodeAnswer(EncodeAnswer(a));
  EXPECT_EQ(b.status, WireAnswer::Status::kError);
  EXPECT_EQ(b.error, a.error);
}

TEST(Wire, EveryTruncationAndTrailingByteIsRefused) {
  WireTask t;
  t.params = {{"kp_1", 1.0}, {"kd_2", 2.0}};
  const std::vector<unsigned char> task = EncodeTask(t);
  const std::vector<unsigned char> answer = EncodeAnswer(SampleAnswer());
  for (size_t n = 0; n < task.size(); ++n) {
    EXPECT_THROW(DecodeTask({task.begin(), task.begin() + static_cast<std::ptrdiff_t>(n)}), WireError) << n;
  }
  for (size_t n = 0; n < answer.size(); ++n) {
    EXPECT_THROW(DecodeAnswer({answer.begin(), answer.begin() + static_cast<std::ptrdiff_t>(n)}), WireError) << n;
  }
  std::vector<unsigned char> longer = task;
  longer.push_back(0);
  EXPECT_THROW(DecodeTask(longer), WireError);
}

TEST(Wire, HugeCountsAreRefusedBeforeAllocating) {
  WireTask t;
  std::vector<unsigned char> bytes = EncodeTask(t);
  // The parameter count (4 bytes after id, scenario and the flag) claims 4 billion entries.
  for (size_t i = 17; i < 21; ++i) bytes[i] = 0xff;
  EXPECT_THROW(DecodeTask(bytes), WireError);
  std::vector<unsigned char> answer = EncodeAnswer(SampleAnswer());
  // The record's channel count follows id (8), status (1), cost (8), 24 axis values, 5 scalars (8 + 8 + 8 + 1 + 8).
  const size_t channels = 8 + 1 + 8 + 24 * 8 + 8 + 8 + 8 + 1 + 8;
  for (size_t i = channels; i < channels + 4; ++i) answer[i] = 0xff;
  EXPECT_THROW(DecodeAnswer(answer), WireError);
}

TEST(Wire, BadFlagAndStatusAreRefused) {
  std::vector<unsigned char> task = EncodeTask({});
  task[16] = 2;
  EXPECT_THROW(DecodeTask(task), WireError);
  std::vector<unsigned char> answer = EncodeAnswer({});
  answer[8] = 9;
  EXPECT_THROW(DecodeAnswer(answer), WireError);
}

}  // namespace
}  // namespace vt
