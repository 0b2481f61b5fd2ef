// The ablation table of docs/model.md on paper-case2: each block switched off
// in turn, against the defaults. The sizes asserted are the measured ones with
// a margin; where a block does not help at the defaults the test says so.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/controller_registry.h"
#include "engine/simulator.h"

namespace vt {
namespace {

struct Sums {
  double itae;       ///< against eta_d (the paper's ITAE)
  double loop;       ///< against eta_d* (itae_vs_filtered)
  double variation;  ///< total variation of tau (chattering)
  bool diverged;
};

Sums Case2(std::map<std::string, double> params) {
  // The faithful reference filter unless a row says otherwise, so the table's
  // rows stay what they say if a default changes.
  params.try_emplace("lag_comp", 0);
  params.try_emplace("ref_bypass", 0);
  SimOptions options;
  options.record = false;
  auto ctl = MakeController({"tlc", std::move(params), {}});
  const Metrics m = Simulate(FindScenario("paper-case2"), *ctl, options).metrics;
  auto sum = [](const Axis3& a) { return a[0] + a[1] + a[2]; };
  return {sum(m.itae), sum(m.itae_vs_filtered), sum(m.total_variation), m.diverged};
}

class TlcAblation : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { defaults_ = Case2({}); }
  static double Change(const Sums& off) { return off.itae / defaults_.itae - 1.0; }
  static Sums defaults_;
};
Sums TlcAblation::defaults_;

TEST_F(TlcAblation, DefaultsAreTheMeasuredBaseline) {
  EXPECT_NEAR(defaults_.itae, 87.32, 0.5);
  EXPECT_NEAR(defaults_.loop, 14.16, 0.3);
  EXPECT_FALSE(defaults_.diverged);
}

TEST_F(TlcAblation, WithoutTheEsoItaeRises17PercentAndTheLoopErrorFourfold) {
  const Sums off = Case2({{"eso", 0}});
  EXPECT_GT(Change(off), 0.12);  // measured +17.4 %
  EXPECT_LT(Change(off), 0.23);
  EXPECT_GT(off.loop / defaults_.loop, 3.5);  // measured 57.8 / 14.16 = 4.08
  EXPECT_LT(off.loop / defaults_.loop, 4.6);
}

TEST_F(TlcAblation, TheNeuralNetworkMakesNoMeasurableDifferenceBesideTheEso) {
  // At the defaults the ESO already estimates the lumped theta F1 + d and Psi3
  // stays ~1e-4, so v_n ~ Psi3^3 / kappa is negligible: measured |change| < 1e-5.
  EXPECT_LT(std::abs(Change(Case2({{"nn", 0}}))), 1e-3);
}

TEST_F(TlcAblation, TheNeuralNetworkDoesItsJobWhenTheEsoIsOff) {
  const Sums bare = Case2({{"eso", 0}, {"nn", 0}, {"robust", 0}});
  const Sums nn = Case2({{"eso", 0}, {"robust", 0}, {"q2", 30}, {"kappa", 1e-4}});
  EXPECT_LT(nn.loop, 0.6 * bare.loop);  // measured 26.41 against 58.03
}

TEST_F(TlcAblation, TheRobustTermMakesNoMeasurableDifferenceAtTheDefaults) {
  EXPECT_LT(std::abs(Change(Case2({{"robust", 0}}))), 1e-3);  // measured 2e-5
}

TEST_F(TlcAblation, TheAuxiliarySystemMakesNoMeasurableDifference) {
  // (42) keeps zeta near the sigma-ball while saturated (auxiliary_system_test),
  // so u_s = K_s zeta stays ~K_s sigma: measured |change| < 1e-5.
  EXPECT_LT(std::abs(Change(Case2({{"aux", 0}}))), 1e-3);
  EXPECT_LT(std::abs(Change(Case2({{"aux_ball", 0}}))), 1e-3);
}

TEST_F(TlcAblation, SoldInsteadOfNtdMultipliesItaeByItsLongerLag) {
  // SOLD with T_m = 0.5 s lags the ramp by 2 T_m = 1 s instead of 2 h = 0.02 s;
  // the loop's own error is unchanged (13.65 against 14.16).
  const Sums off = Case2({{"ntd", 0}});
  EXPECT_GT(off.itae / defaults_.itae, 40.0);  // measured 43.8
  EXPECT_LT(off.itae / defaults_.itae, 48.0);
  EXPECT_NEAR(off.loop, defaults_.loop, 0.1 * defaults_.loop);
}

TEST_F(TlcAblation, WithoutAntiWindupThePaperStructureLosesTheCircle) {
  // The PI integrators wind up in the saturated start; with the Table 2 gains
  // the paper's structure does not recover (measured ITAE sum 3.2e5, |e| ~ 6 m).
  const Sums off = Case2({{"anti_windup", 0}});
  EXPECT_GT(off.itae, 1000.0 * defaults_.itae);
}

TEST_F(TlcAblation, SgnInsteadOfTheBoundaryLayerChattersAtTheSameItae) {
  const Sums off = Case2({{"robust_eps", 0}});
  EXPECT_NEAR(off.itae, defaults_.itae, 0.005 * defaults_.itae);  // measured +0.08 %
  EXPECT_GT(off.variation, 30.0 * defaults_.variation);           // measured 59 x
}

TEST_F(TlcAblation, LagCompensationLeavesOnlyTheLoopError) {
  const Sums on = Case2({{"lag_comp", 1}});
  EXPECT_NEAR(on.itae, defaults_.loop, 0.01 * defaults_.loop);  // measured 14.18 against 14.16
}

}  // namespace
}  // namespace vt
