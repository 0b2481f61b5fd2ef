// tlc's optional code paths allocate nothing per step either (the registry-wide
// test covers its defaults only): SOLD, NTD sub-steps, lag compensation,
// bypass, sgn, the frozen ball, every block off.
#include <gtest/gtest.h>

#include "engine/controller_registry.h"
#include "engine/simulator.h"
#include "no_allocation.h"

namespace vt {
namespace {

long StepLoopAllocations(const std::map<std::string, double>& params) {
  Scenario s = FindScenario("paper-case2");
  s.T = 20.0;
  auto ctl = MakeController({"tlc", params, {}});
  SimOptions options;
  options.record = false;
  Simulate(s, *ctl, options);
  testing::ArmAllocationCounter(true);
  const long before = testing::AllocationCount();
  Simulate(s, *ctl, options);
  const long short_run = testing::AllocationCount() - before;
  s.T = 40.0;
  const long before2 = testing::AllocationCount();
  Simulate(s, *ctl, options);
  const long long_run = testing::AllocationCount() - before2;
  testing::ArmAllocationCounter(false);
  return long_run - short_run;
}

TEST(NoAllocation, TlcOptionsStepLoopAllocatesNothing) {
  const std::map<std::string, double> configs[] = {
      {{"ntd", 0}},
      {{"ntd", 0}, {"sold_form", 0}, {"lag_comp", 1}},
      {{"h1", 0.001}, {"r1", 500}, {"lag_comp", 1}},
      {{"h1", 1e-4}, {"r1", 20}, {"ntd_closed_form", 0}},
      {{"ref_bypass", 1}},
      {{"robust_eps", 0}, {"aux_ball", 0}, {"anti_windup", 0}, {"damping_rule", 0}},
      {{"eso", 0}, {"nn", 0}, {"robust", 0}, {"aux", 0}},
      {{"nn_nodes", 25}},
  };
  for (const auto& c : configs) {
    std::string label;
    for (const auto& [k, v] : c) label += k + "=" + std::to_string(v) + " ";
    EXPECT_EQ(StepLoopAllocations(c), 0) << label;
  }
}

}  // namespace
}  // namespace vt
