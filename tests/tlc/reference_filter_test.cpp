// fhan, the NTD of eq. (18), SOLD of eq. (17) and the reference filter's
// options (sub-stepping, lag compensation, bypass).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "engine/tlc/fhan.h"
#include "engine/tlc/ntd.h"
#include "engine/tlc/reference_filter.h"
#include "engine/tlc/sold.h"

namespace vt::tlc {
namespace {

constexpr double kH = 0.01;

struct Peak {
  double max_position{-1e300};
  double max_abs_derivative{0.0};
};

// Steps a filter from rest at 0 towards a constant reference `target` for T seconds.
template <typename Filter>
Peak StepResponse(Filter& f, double target, double T) {
  f.Reset(Vec3::Zero(), Vec3::Zero(), kH);
  Peak p;
  for (long k = 0; k < std::lround(T / kH); ++k) {
    f.Step(Vec3::Constant(target));
    p.max_position = std::max(p.max_position, f.position()(0));
    p.max_abs_derivative = std::max(p.max_abs_derivative, std::abs(f.derivative()(0)));
  }
  return p;
}

TEST(Fhan, NeverExceedsTheAccelerationBound) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int i = 0; i < 10000; ++i) {
    const double r = std::abs(u(rng)) + 0.1, h0 = 0.001 + std::abs(u(rng)) * 0.01;
    EXPECT_LE(std::abs(Fhan(u(rng), u(rng), r, h0)), r * (1 + 1e-12));
  }
}

TEST(Fhan, InsideItsLinearZoneIsTheDeadbeatLaw) {
  const double r = 20.0, h0 = 0.01;  // d = r h0^2 = 2e-3
  const double x1 = 3e-4, x2 = -0.02;
  EXPECT_NEAR(Fhan(x1, x2, r, h0), -(x1 + 2 * h0 * x2) / (h0 * h0), 1e-9);
}

TEST(Ntd, UnitStepDoesNotOvershootAndItsDerivativeStaysWithinTheR1Bound) {
  for (double r1 : {1.0, 20.0, 100.0}) {
    Ntd ntd({r1, kH});
    const Peak p = StepResponse(ntd, 1.0, 20.0);
    EXPECT_LE(p.max_position, 1.01) << "r1 = " << r1;
    EXPECT_NEAR(ntd.position()(0), 1.0, 1e-9) << "settles exactly";
    // Time-optimal with |acceleration| <= r1: peak speed sqrt(r1 * distance).
    EXPECT_LE(p.max_abs_derivative, std::sqrt(r1 * 1.0) + r1 * kH) << "r1 = " << r1;
    EXPECT_GE(p.max_abs_derivative, 0.9 * std::sqrt(r1 * 1.0)) << "r1 = " << r1;
  }
}

TEST(Ntd, LargeInitialMismatchPeaksInSoldButNotInNtd) {
  // Section III.B.1: from z1(0) = 0 towards eta_d = 1 m. SOLD with the NTD's
  // ramp lag (T_m = h1, both lag a ramp by 2 h1) peaks at 1 / (e T_m) = 36.8 m/s
  // (sampled exactly at t = T_m); the NTD's derivative stays near sqrt(r1).
  Sold sold({kH, Sold::Form::kCriticallyDamped});
  const Peak sp = StepResponse(sold, 1.0, 2.0);
  EXPECT_NEAR(sp.max_abs_derivative, 1.0 / (std::exp(1.0) * kH), 1e-6);
  EXPECT_NEAR(sp.max_abs_derivative, 36.79, 0.01);
  Ntd ntd({20.0, kH});
  const Peak np = StepResponse(ntd, 1.0, 2.0);
  EXPECT_NEAR(np.max_abs_derivative, 4.40, 0.05);  // measured 4.40; sqrt(20) = 4.47
  EXPECT_GT(sp.max_abs_derivative / np.max_abs_derivative, 8.0);
}

TEST(Sold, AsPrintedFormIsUnderdampedForSmallTm) {
  // s^2 + 2 s + 1/T_m: damping sqrt(T_m) = 0.1 at T_m = 0.01, so it overshoots.
  Sold printed({0.01, Sold::Form::kAsPrinted});
  EXPECT_GT(StepResponse(printed, 1.0, 10.0).max_position, 1.5);
  Sold critical({0.01, Sold::Form::kCriticallyDamped});
  EXPECT_LE(StepResponse(critical, 1.0, 10.0).max_position, 1.0 + 1e-9);
}

TEST(Ntd, WithH1EqualHIsATwoSampleDelayInItsLinearZone) {
  // eta_d*(k+2) = eta_d(k) exactly: the source of the lag 2 h1 |eta_d_dot|.
  Ntd ntd({20.0, kH});
  auto ref = [](long k) { return Vec3(0.1 * std::sin(0.5 * k * kH), 2.5 * std::sin(0.02 * k * kH), 0.02 * k * kH); };
  ntd.Reset(ref(0), Vec3::Zero(), kH);
  std::vector<Vec3> out;
  for (long k = 0; k < 2000; ++k) {
    out.push_back(ntd.position());
    ntd.Step(ref(k));
  }
  for (long k = 10; k + 2 < 2000; ++k) EXPECT_LT((out[k + 2] - ref(k)).norm(), 1e-12) << k;
}

double RampLag(double h1, double r1, ReferenceFilter::Kind kind = ReferenceFilter::Kind::kNtd) {
  ReferenceFilter::Params p;
  p.kind = kind;
  p.ntd = {r1, h1};
  p.lag_compensation = true;
  ReferenceFilter f(p);
  ReferenceSample r0;
  r0.eta.setZero();
  f.Reset(r0, kH);
  return f.lag();
}

TEST(ReferenceFilter, MeasuredRampLagIsTwoSamplesOrHPlusH1WhenSubStepped) {
  EXPECT_NEAR(RampLag(kH, 20.0), 2 * kH, 1e-9);
  // Sub-stepped: the interpolated input reaches eta_d(k) at the end of sample k
  // (one sample late) and the deadbeat sub-steps add one sub-step h1.
  EXPECT_NEAR(RampLag(kH / 10, 500.0), kH + kH / 10, 1e-9);
  EXPECT_NEAR(RampLag(0.0, 20.0, ReferenceFilter::Kind::kBypass), 0.0, 0.0);
  Sold::Params sp{0.5, Sold::Form::kCriticallyDamped};
  ReferenceFilter::Params p;
  p.kind = ReferenceFilter::Kind::kSold;
  p.sold = sp;
  p.lag_compensation = true;
  ReferenceFilter f(p);
  ReferenceSample r0;
  r0.eta.setZero();
  f.Reset(r0, kH);
  EXPECT_NEAR(f.lag(), 2 * 0.5 + kH / 2, 2e-3);  // 2 T_m plus half a sample of the held input
}

TEST(ReferenceFilter, SubSteppingFollowsARampWithoutStairs) {
  // With the reference held the deadbeat sub-steps would settle on each stair
  // and the derivative would drop to 0; interpolated it follows the slope.
  Ntd ntd({500.0, kH / 10});
  ntd.Reset(Vec3::Zero(), Vec3::Zero(), kH);
  for (long k = 0; k < 500; ++k) ntd.Step(Vec3::Constant(0.05 * k * kH));
  EXPECT_NEAR(ntd.derivative()(0), 0.05, 1e-9);
  EXPECT_EQ(ntd.telemetry().substeps, 10);
}

TEST(ReferenceFilter, LagCompensationRemovesTheRampLagAndBypassPassesThrough) {
  ReferenceFilter::Params p;
  p.lag_compensation = true;
  ReferenceFilter f(p);
  ReferenceSample s;
  s.eta.setZero();
  s.eta_dot = Vec3(0.05, 0.05, 0.02);
  f.Reset(s, kH);
  for (long k = 0; k < 1000; ++k) {
    s.eta = s.eta_dot * (k * kH);
    if (k > 10) {
      const ReferenceFilter::Output o = f.Current(s);
      ASSERT_LT((o.eta - s.eta).norm(), 1e-12) << k;
      ASSERT_LT((o.eta_dot - s.eta_dot).norm(), 1e-12) << k;
    }
    f.Step(s);
  }
  ReferenceFilter::Params b;
  b.kind = ReferenceFilter::Kind::kBypass;
  ReferenceFilter bypass(b);
  bypass.Reset(s, kH);
  EXPECT_EQ(bypass.Current(s).eta, s.eta);
  EXPECT_EQ(bypass.Current(s).eta_dot, s.eta_dot);
}

}  // namespace
}  // namespace vt::tlc
