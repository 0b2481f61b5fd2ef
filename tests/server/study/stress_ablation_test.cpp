// reproduce --ablation: which of tlc's blocks does measurable work, and where.
// Values are the measured ones (deterministic runs); the margins only cover
// floating-point differences between compilers.
#include "server/study/stress_ablation.h"

#include <gtest/gtest.h>

namespace vt {
namespace {

const json &Ablation() {
  static const json j = [] {
    SimOptions options;
    options.record = false;
    return StressAblationToJson(RunStudy(StressAblationJobs(), options));
  }();
  return j;
}

const json &Row(const std::string &name, const std::string &removed) {
  for (const json &c : Ablation()["cases"]) {
    if (c["name"] != name) continue;
    for (const json &r : c["rows"]) {
      if (r["removed"] == removed) return r;
    }
  }
  throw std::logic_error("no row " + name + " / " + removed);
}

double Change(const std::string &name, const std::string &removed) {
  return Row(name, removed)["change_percent"].get<double>();
}

TEST(StressAblation, AtTheDefaultsOnlyTheEsoDoesMeasurableWork) {
  EXPECT_NEAR(Change("defaults", "eso"), 308.2, 0.5);
  for (const char *block : {"nn", "robust", "aux"}) EXPECT_LT(std::abs(Change("defaults", block)), 0.1) << block;
  EXPECT_LT(std::abs(Change("theta-20", "nn")), 0.1);
  EXPECT_NEAR(Change("theta-20", "robust"), 0.4, 0.1);
}

TEST(StressAblation, TheNnEarnsItsPlaceWhenTheEsoIsAbsentOrSlow) {
  EXPECT_NEAR(Change("no-eso-strong-nn", "nn"), 137.6, 0.5);
  EXPECT_NEAR(Change("slow-eso-strong-nn", "nn"), 93.4, 0.5);
  // In case 2 the same strong NN saturates all three inputs most of the run:
  // removing it helps. The saturated run is sensitive at rounding level: moving
  // gamma1 by 1e-11..1e-10 relative moves this change between -59.2 and -60.4
  // (measured), so it is pinned to that spread, not to one rounding's digits.
  EXPECT_NEAR(Change("no-eso-strong-nn-case2", "nn"), -59.8, 0.7);
  EXPECT_GT(Row("no-eso-strong-nn-case2", "")["saturated_fraction"][1].get<double>(), 0.7);
}

TEST(StressAblation, TheRobustTermEarnsItsPlaceBesideASlowEso) {
  EXPECT_NEAR(Change("slow-eso-strong-robust", "robust"), 54.5, 0.5);
  // Saturated too: moving gamma by 1e-12..1e-9 relative moves this change
  // between -2.51 and -2.90 (measured); it stays far from the 10 % that counts.
  EXPECT_NEAR(Change("strong-robust", "robust"), -2.7, 0.25);
}

TEST(StressAblation, TheAuxiliarySystemDoesNoMeasurableWorkAndRecoversNoSaturation) {
  for (const char *c : {"limits-9", "limits-8", "paper-structure", "paper-structure-strong-aux"}) {
    EXPECT_LT(std::abs(Change(c, "aux")), 0.1) << c;
  }
  // Without anti-windup at the default gains the loop stays saturated with or
  // without it.
  for (const char *removed : {"", "aux"}) {
    EXPECT_GT(Row("paper-structure-default-gains", removed)["saturated_fraction"][1].get<double>(), 0.99);
  }
}

}  // namespace
}  // namespace vt
