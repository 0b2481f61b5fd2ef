// The NTD's closed form over a sample (NtdLinearMap) against sub-stepping the
// same NTD: over the paper's reference and over random inputs, including
// states outside fhan's linear zone, where the NTD must fall back exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "engine/reference.h"
#include "engine/scenario.h"
#include "engine/tlc/ntd.h"

namespace vt::tlc {
namespace {

// The stated tolerance of the closed form against sub-stepping, in units of
// the position scale S = max(1 m, |eta_d*|): positions to 1e-11 S and
// derivatives to 1e-11 S / h1 (the deadbeat NTD's derivative is a position
// difference over ~h1, so its rounding scales so); worst cases are printed.
constexpr double kPositionTolerance = 1e-11;
constexpr double kDerivativeTolerance = 1e-11;

struct Comparison {
  long samples{0};
  long closed_form_axes{0};
  double worst_position{0.0};    ///< in units of S
  double worst_derivative{0.0};  ///< in units of S / h1
};

void Compare(const Ntd& fast, const Ntd& reference, Comparison& c) {
  ++c.samples;
  c.closed_form_axes += fast.telemetry().closed_form_axes;
  for (int i = 0; i < 3; ++i) {
    const double p = reference.position()(i), d = reference.derivative()(i);
    const double scale = std::max(1.0, std::abs(p));
    c.worst_position = std::max(c.worst_position, std::abs(fast.position()(i) - p) / scale);
    c.worst_derivative =
        std::max(c.worst_derivative, std::abs(fast.derivative()(i) - d) * reference.params().h1 / scale);
  }
}

// The paper's circle (both cases share it) over its first 100 s.
Comparison PaperReference(double r1, double h1) {
  const Scenario s = FindScenario("paper-case1");
  const ReferenceGenerator ref(s.reference);
  Ntd fast({r1, h1}), reference({r1, h1});
  fast.Reset(ref.At(0.0).eta, Vec3::Zero(), s.h);
  reference.Reset(ref.At(0.0).eta, Vec3::Zero(), s.h);
  Comparison c;
  for (long k = 0; k < std::lround(100.0 / s.h); ++k) {
    const Vec3 eta_d = ref.At(static_cast<double>(k) * s.h).eta;
    fast.Step(eta_d);
    reference.StepBySubsteps(eta_d);
    Compare(fast, reference, c);
  }
  return c;
}

TEST(NtdLinearMap, MatchesSubsteppingOverThePaperReference) {
  struct Case {
    double r1, h1;
    double min_closed_form_share;  // of axis-samples
  };
  // The tuned tlc (bench/tuning_specs/tlc.best.params.json), the defaults' r1 at
  // the smallest h1, and points between.
  for (const Case& k : {Case{1996.7447981625469, 0.00010009637966305539, 0.99}, Case{20.0, 1e-4, 0.0},
                        Case{1e4, 1e-4, 0.99}, Case{500.0, 0.001, 0.9}, Case{20.0, 0.003, 0.0},
                        Case{200.0, 0.0007, 0.5}}) {
    {
      const Comparison c = PaperReference(k.r1, k.h1);
      const double share = static_cast<double>(c.closed_form_axes) / (3.0 * c.samples);
      SCOPED_TRACE(testing::Message() << "r1 = " << k.r1 << " h1 = " << k.h1 << " closed form share "
                                      << share << " worst position " << c.worst_position << " derivative "
                                      << c.worst_derivative);
      std::cout << testing::Message() << "paper reference r1 = " << k.r1 << " h1 = " << k.h1 << ": closed form "
                << share << ", worst position / S " << c.worst_position << ", derivative h1 / S "
                << c.worst_derivative << "\n";
      EXPECT_GE(share, k.min_closed_form_share);
      EXPECT_LE(c.worst_position, kPositionTolerance);
      EXPECT_LE(c.worst_derivative, kDerivativeTolerance);
    }
  }
}

TEST(NtdLinearMap, MatchesSubsteppingOnRandomInputsInAndOutOfTheZone) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, unit(rng)); };
  Comparison c;
  long fallbacks = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const double r1 = log_uniform(0.01, 1e4), h1 = log_uniform(1e-4, 0.02), h = 0.01;
    Ntd fast({r1, h1}), reference({r1, h1});
    Vec3 eta = Vec3::Random() * 10.0, deta = Vec3::Random() * log_uniform(1e-6, 1.0);
    fast.Reset(eta, deta, h);
    reference.Reset(eta, deta, h);
    const double step_size = log_uniform(1e-9, 1.0);
    for (int k = 0; k < 200; ++k) {
      // A random walk, with now and then a jump far outside the linear zone.
      eta += Vec3::Random() * (unit(rng) < 0.02 ? 1.0 : step_size);
      fast.Step(eta);
      reference.StepBySubsteps(eta);
      Compare(fast, reference, c);
      fallbacks += 3 - fast.telemetry().closed_form_axes;
    }
  }
  std::cout << "random: " << c.closed_form_axes << " closed-form and " << fallbacks
            << " sub-stepped axis-samples, worst position / S " << c.worst_position << ", derivative h1 / S "
            << c.worst_derivative << "\n";
  EXPECT_GT(c.closed_form_axes, 10000);
  EXPECT_GT(fallbacks, 10000);
  EXPECT_LE(c.worst_position, kPositionTolerance);
  EXPECT_LE(c.worst_derivative, kDerivativeTolerance);
}

TEST(NtdLinearMap, OneStepPerSampleAndFallbacksAreBitForBit) {
  // h1 = h (the paper's NTD, one fhan per sample) never uses the map; far from
  // the zone (a 1 m jump with r1 = 20) every axis is sub-stepped: both are
  // the sub-stepped result exactly.
  for (double h1 : {0.01, 1e-3}) {
    Ntd fast({20.0, h1}), reference({20.0, h1});
    fast.Reset(Vec3::Zero(), Vec3::Zero(), 0.01);
    reference.Reset(Vec3::Zero(), Vec3::Zero(), 0.01);
    for (int k = 0; k < 20; ++k) {
      const Vec3 eta_d = Vec3(1.0, -2.0, 0.5) * (1.0 + 0.01 * k);
      fast.Step(eta_d);
      reference.StepBySubsteps(eta_d);
      EXPECT_EQ(fast.telemetry().closed_form_axes, 0);
      for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(fast.position()(i), reference.position()(i));
        EXPECT_EQ(fast.derivative()(i), reference.derivative()(i));
      }
    }
  }
}

TEST(NtdLinearMap, TheBoundDecidesAsTheExactZoneTest) {
  // AInZone accepts by the bound |a0| + M |q| where that is enough; its
  // answer must be the exact test's everywhere, above all near the edge
  // |a| = d, where the bound hands over to the exact test.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0), sym(-1.0, 1.0);
  const auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, unit(rng)); };
  long inside = 0, outside = 0;
  for (int config = 0; config < 200; ++config) {
    const int n = 2 + static_cast<int>(unit(rng) * 150);
    const double h1 = log_uniform(1e-4, 0.01), hs = h1 * log_uniform(1e-3, 1.0), r1 = log_uniform(0.1, 1e4);
    const double d = r1 * h1 * h1;
    NtdLinearMap map;
    map.Configure(n, hs, h1, d);
    if (!map.valid()) continue;
    for (int k = 0; k < 2000; ++k) {
      // Scales from far inside to just past d, and exact multiples of d.
      const double scale = d * (k % 4 == 0 ? 1.0 : log_uniform(1e-3, 3.0));
      const double a0 = sym(rng) * scale, y0 = sym(rng) * scale * log_uniform(1e-3, 1e3);
      const double exact = map.LargestA(a0, y0);
      const bool in_zone = map.AInZone(a0, y0);
      ASSERT_EQ(in_zone, exact < d) << "n " << n << " hs " << hs << " h1 " << h1 << " a0 " << a0 << " y0 " << y0;
      (in_zone ? inside : outside)++;
    }
  }
  std::cout << "zone test: " << inside << " inside, " << outside << " outside\n";
  EXPECT_GT(inside, 10000);
  EXPECT_GT(outside, 10000);
}

TEST(NtdLinearMap, RefusesAStateOutsideTheZoneAndLeavesItUnchanged) {
  NtdLinearMap map;
  const double h1 = 1e-4, r1 = 20.0, d = r1 * h1 * h1;
  map.Configure(100, 1e-4, h1, d);
  ASSERT_TRUE(map.valid());
  double x1 = 0.0, x2 = 0.0;
  EXPECT_FALSE(map.Advance(x1, x2, 0.0, 1.0));  // a 1 m step: |y| far beyond d = 2e-7
  EXPECT_EQ(x1, 0.0);
  EXPECT_EQ(x2, 0.0);
  EXPECT_TRUE(map.Advance(x1, x2, 0.0, 1e-9));  // a 1 nm ramp stays inside
  EXPECT_GT(x1, 0.0);
  map.Configure(2, 0.0050000001, 0.005, 20.0 * 0.005 * 0.005);  // hs a hair above h1: lambda < 0
  EXPECT_FALSE(map.valid());
}

}  // namespace
}  // namespace vt::tlc
