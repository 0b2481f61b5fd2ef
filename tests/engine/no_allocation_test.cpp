// Fails on any heap allocation inside the step loop (Drake's
// simulator_limit_malloc_test idea): global operator new counts while armed.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "engine/controller_registry.h"
#include "engine/simulator.h"
#include "no_allocation.h"

namespace {
std::atomic<bool> g_armed{false};
std::atomic<long> g_count{0};
}  // namespace

void* operator new(std::size_t n) {
  if (g_armed.load(std::memory_order_relaxed)) g_count.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace vt::testing {
void ArmAllocationCounter(bool on) { g_armed.store(on); }
long AllocationCount() { return g_count.load(); }
}  // namespace vt::testing

namespace vt {
namespace {

SimOptions MetricsOnly() {
  SimOptions options;
  options.record = false;
  return options;
}

// Steps a controller with the simulator's own order and counts allocations
// after the first sample (initialisation may allocate).
long AllocationsInStepLoop(const std::string& controller, const Scenario& s,
                           const SimOptions& options = MetricsOnly()) {
  auto ctl = MakeController({controller, {}, {}});
  Simulate(s, *ctl, options);  // warm-up: reaches every branch once
  // Now count a whole run: only Simulate's set-up may allocate, nothing per step.
  testing::ArmAllocationCounter(true);
  const long before = testing::AllocationCount();
  Simulate(s, *ctl, options);
  const long short_run = testing::AllocationCount() - before;
  Scenario longer = s;
  longer.T = 2 * s.T;
  const long before2 = testing::AllocationCount();
  Simulate(longer, *ctl, options);
  const long long_run = testing::AllocationCount() - before2;
  testing::ArmAllocationCounter(false);
  return long_run - short_run;  // per-step allocations would double this
}
long AllocationsInStepLoop(const std::string& controller, const std::string& scenario) {
  return AllocationsInStepLoop(controller, FindScenario(scenario));
}

// A sink that keeps only a checksum: whatever it is given, nothing is allocated per chunk.
class SummingSink : public RecordSink {
 public:
  void Write(const Record& chunk, size_t samples) override {
    for (size_t i = 0; i < samples; ++i) sum += chunk[kX][i];
    ++chunks;
  }
  double sum{0.0};
  long chunks{0};
};

TEST(NoAllocation, RecordingThroughASinkAllocatesNothingPerStepOrChunk) {
  Scenario s = FindScenario("paper-case2");
  s.T = 3.0 * kRecordChunkSamples * s.h;
  SummingSink sink;
  SimOptions options;
  options.sink = &sink;
  EXPECT_EQ(AllocationsInStepLoop("tlc", s, options), 0);
  EXPECT_GE(sink.chunks, 3 + 3 + 6);  // the warm-up, the run and the longer run
}

TEST(NoAllocation, PidStepLoopAllocatesNothing) { EXPECT_EQ(AllocationsInStepLoop("pid", "paper-case2"), 0); }

TEST(NoAllocation, EveryControllerStepLoopAllocatesNothing) {
  for (const ControllerInfo& info : Controllers()) {
    EXPECT_EQ(AllocationsInStepLoop(info.name, "paper-case2"), 0) << info.name;
  }
}

}  // namespace
}  // namespace vt

namespace vt {
namespace {

// Every reference kind and every disturbance kind at once, with model error.
TEST(NoAllocation, NewReferencesDisturbancesAndModelErrorAllocateNothing) {
  for (const char* name : {"otter-lemniscate", "supply-waypoints", "cybership2-survey", "cybership2-table"}) {
    Scenario s = FindScenario(name);
    s.T = 20.0;
    s.disturbance.gauss_markov.sigma = s.tau_max * 0.05;
    s.disturbance.gauss_markov.time_constant = Vec3::Constant(5.0);
    s.disturbance.waves.hs = 1.0;
    s.disturbance.waves.gain = s.tau_max * 0.01;
    s.disturbance.current = {0.2, 0.5};
    VesselParams model = s.vessel;
    model.m11 *= 1.2;
    s.controller_vessel = model;
    for (const char* controller : {"tlc", "pid", "adsmc"}) {
      EXPECT_EQ(AllocationsInStepLoop(controller, s), 0) << name << " " << controller;
    }
  }
}

}  // namespace
}  // namespace vt
