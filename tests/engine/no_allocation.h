#pragma once
// The counting allocator of no_allocation_test.cpp, for other tests of this suite.
namespace vt::testing {
void ArmAllocationCounter(bool on);
long AllocationCount();
}  // namespace vt::testing
