// The NTD's sub-step loop (FhanKernel, the axes interleaved) against eq. (18)
// as written (Fhan, one axis after the other): the same bits, on the paper's
// reference at the tuner's (r1, h1) and on random inputs in every zone of fhan.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "engine/reference.h"
#include "engine/scenario.h"
#include "engine/tlc/fhan.h"
#include "engine/tlc/ntd.h"

namespace vt::tlc {
namespace {

std::uint64_t Bits(double x) { return std::bit_cast<std::uint64_t>(x); }

bool SameBits(const Ntd& a, const Ntd& b) {
  for (int i = 0; i < 3; ++i) {
    if (Bits(a.position()(i)) != Bits(b.position()(i)) || Bits(a.derivative()(i)) != Bits(b.derivative()(i))) {
      return false;
    }
  }
  return true;
}

TEST(FhanKernel, EqualsFhanBitForBitInEveryZone) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, unit(rng)); };
  const auto sign = [&] { return unit(rng) < 0.5 ? -1.0 : 1.0; };
  long linear = 0, sqrt_zone = 0, saturated = 0, on_the_curve = 0, mismatches = 0;
  const double inf = std::numeric_limits<double>::infinity();
  for (int trial = 0; trial < 200000; ++trial) {
    const double r = log_uniform(0.01, 1e4), h0 = log_uniform(1e-4, 1.0), d = r * h0 * h0;
    // x2 from 0 to far beyond r h0; x1 around -h0 x2 (y near 0) or anywhere.
    const double x2 = sign() * log_uniform(1e-12, 1e3) * r * h0;
    double x1 = unit(rng) < 0.5 ? -h0 * x2 + sign() * log_uniform(1e-6, 10.0) * d : sign() * log_uniform(1e-12, 1e6);
    if (trial % 3 == 0) {
      // The sqrt zone: |y| > d and a = h0 x2 + sgn(y) (sqrt(d^2 + 8 d |y|) - d) / 2 within (-d, d).
      const double y = sign() * d * log_uniform(1.001, 1e6);
      const double g = (std::sqrt(d * (d + 8.0 * std::abs(y))) - d) / 2.0;
      // Every other one on the switching curve a = 0, where a ramp tracked in
      // steady state sits (a often rounds to exactly +0 there).
      const double offset = trial % 2 == 0 ? 0.0 : d * (2.0 * unit(rng) - 1.0);
      const double x2s = (-(y > 0 ? g : -g) + offset) / h0;
      x1 = y - h0 * x2s;
      const FhanKernel kernel(r, h0);
      const double expected = Fhan(x1, x2s, r, h0);
      if (Bits(expected) != Bits(kernel(x1, x2s))) ++mismatches;
      if (std::abs(expected) < r) ++sqrt_zone;
      if (expected == 0.0) ++on_the_curve;
      continue;
    }
    if (trial % 97 == 0) x1 = -h0 * x2 + d;           // |y| at the zone's edge
    if (trial % 89 == 0) x1 = -2.0 * h0 * x2 + d;     // |a| at the zone's edge, |y| inside
    if (trial % 83 == 0) x1 = -h0 * x2;               // y = 0 (up to rounding)
    const FhanKernel kernel(r, h0);
    const double expected = Fhan(x1, x2, r, h0), got = kernel(x1, x2);
    if (Bits(expected) != Bits(got)) ++mismatches;
    const double y = x1 + h0 * x2;
    if (std::abs(y) < d && std::abs(x1 + 2 * h0 * x2) < d) ++linear;
    else if (std::abs(expected) < r) ++sqrt_zone;
    else ++saturated;
  }
  // Signed zeros (an axis at rest), overflow (a / d = inf: the formula's NaN;
  // d so large that sqrt(d (d + 8 |y|)) overflows), NaN and inf.
  const double specials[] = {0.0, -0.0, 1e-320, -1e-320, 1e-160, 1e300, -1e300, 1.7e308, inf, -inf, std::nan("")};
  for (double x1 : specials) {
    for (double x2 : specials) {
      for (double h0 : {1e-4, 0.01, 1.0}) {
        for (double r : {20.0, 1e150, 1e300}) {
          const double expected = Fhan(x1, x2, r, h0), got = FhanKernel(r, h0)(x1, x2);
          EXPECT_TRUE(Bits(expected) == Bits(got) || (std::isnan(expected) && std::isnan(got)))
              << "x1 " << x1 << " x2 " << x2 << " h0 " << h0 << " r " << r << ": " << expected << " against " << got;
        }
      }
    }
  }
  // A state the tuned NTD reached on the paper's ramp, a = +0 exactly.
  EXPECT_EQ(Bits(FhanKernel(20.0, 1e-4)(-1.3000000000000003e-05, 0.02)), Bits(-0.0));
  EXPECT_EQ(Bits(Fhan(-1.3000000000000003e-05, 0.02, 20.0, 1e-4)), Bits(-0.0));
  std::cout << "fhan zones: linear " << linear << ", sqrt " << sqrt_zone << " (" << on_the_curve
            << " with fhan = 0), saturated " << saturated << "\n";
  EXPECT_GT(on_the_curve, 1000);
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(linear, 10000);
  EXPECT_GT(sqrt_zone, 10000);
  EXPECT_GT(saturated, 10000);
}

// Step (closed form off) against StepBySubsteps, every sample, bit for bit.
long FirstMismatchOnThePaperReference(double r1, double h1) {
  const Scenario s = FindScenario("paper-case1");
  const ReferenceGenerator ref(s.reference);
  Ntd interleaved({r1, h1, false}), written({r1, h1, false});
  interleaved.Reset(ref.At(0.0).eta, Vec3::Zero(), s.h);
  written.Reset(ref.At(0.0).eta, Vec3::Zero(), s.h);
  for (long k = 0; k < std::lround(300.0 / s.h); ++k) {
    const Vec3 eta_d = ref.At(static_cast<double>(k) * s.h).eta;
    interleaved.Step(eta_d);
    written.StepBySubsteps(eta_d);
    if (!SameBits(interleaved, written)) return k;
  }
  return -1;
}

TEST(NtdSubsteps, InterleavedLoopIsEquation18BitForBitOnThePaperReference) {
  // The tuned tlc, the tuner's corner (h1 = 1e-4) at small and large r1 (the
  // sqrt zone and the linear zone), the paper's NTD (h1 = h) and points between.
  for (const auto& [r1, h1] : {std::pair{1996.7447981625469, 0.00010009637966305539}, {20.0, 1e-4}, {0.05, 1e-4},
                               {1e4, 1e-4}, {500.0, 0.001}, {20.0, 0.003}, {20.0, 0.01}, {0.5, 0.01}}) {
    EXPECT_EQ(FirstMismatchOnThePaperReference(r1, h1), -1) << "r1 = " << r1 << " h1 = " << h1;
  }
}

TEST(NtdSubsteps, InterleavedLoopIsEquation18BitForBitOnRandomInputs) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, unit(rng)); };
  long samples = 0, mismatches = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const double r1 = log_uniform(0.01, 1e4), h1 = log_uniform(1e-4, 0.02), h = unit(rng) < 0.5 ? 0.01 : 0.05;
    Ntd interleaved({r1, h1, false}), written({r1, h1, false});
    Vec3 eta = Vec3::Random() * 10.0;
    const Vec3 deta = Vec3::Random() * log_uniform(1e-6, 1.0);
    interleaved.Reset(eta, deta, h);
    written.Reset(eta, deta, h);
    const double step_size = log_uniform(1e-9, 1.0);
    for (int k = 0; k < 100; ++k) {
      eta += Vec3::Random() * (unit(rng) < 0.02 ? 1.0 : step_size);
      interleaved.Step(eta);
      written.StepBySubsteps(eta);
      ++samples;
      if (!SameBits(interleaved, written)) ++mismatches;
    }
  }
  EXPECT_EQ(samples, 30000);
  EXPECT_EQ(mismatches, 0);
}

TEST(NtdSubsteps, ClosedFormOffNeverUsesTheMap) {
  Ntd ntd({1e4, 1e-4, false});
  ntd.Reset(Vec3::Zero(), Vec3::Zero(), 0.01);
  for (int k = 0; k < 10; ++k) {
    ntd.Step(Vec3::Constant(1e-6 * k));  // deep inside the linear zone
    EXPECT_EQ(ntd.telemetry().closed_form_axes, 0);
  }
  Ntd on({1e4, 1e-4});
  on.Reset(Vec3::Zero(), Vec3::Zero(), 0.01);
  on.Step(Vec3::Constant(1e-6));
  EXPECT_EQ(on.telemetry().closed_form_axes, 3);
}

}  // namespace
}  // namespace vt::tlc
