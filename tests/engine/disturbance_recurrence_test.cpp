// DisturbanceGenerator::StagesAtStep (harmonics by rotation recurrence,
// re-anchored every kReanchorSteps steps) against direct sin/cos: the error
// stays at rounding level over a 300 s run and over 1e6 steps, i.e. it does
// not grow with the run's length. The measured figures are printed
// (docs/model.md quotes them).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "engine/disturbance.h"

namespace vt {
namespace {

constexpr double kH = 0.01;

/// The paper's case-2 harmonics plus wave-band ones (0.5-3 rad/s) on every axis.
DisturbanceSpec ManyHarmonics() {
  DisturbanceSpec d = PaperDisturbance(10.0);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 8; ++j) {
      const double omega = 0.5 + 0.31 * j + 0.07 * i;
      d.axes[i].harmonics.push_back({omega, 3.0 / (j + 1), -2.0 / (j + 2)});
    }
  }
  return d;
}

/// Sum of |amplitudes| per axis: the bound of b - constant, the scale errors are relative to.
Vec3 Scale(const DisturbanceSpec& d) {
  Vec3 s = Vec3::Zero();
  for (int i = 0; i < 3; ++i) {
    for (const Harmonic& hm : d.axes[i].harmonics) s(i) += std::abs(hm.sin_amp) + std::abs(hm.cos_amp);
  }
  return s;
}

/// b at t from long double sin/cos of the same double omega, h and k: free
/// of the double argument's rounding (|omega t| up to 3e4 rad here).
Vec3 Reference(const DisturbanceSpec& d, long double t) {
  Vec3 b;
  for (int i = 0; i < 3; ++i) {
    long double sum = d.axes[i].constant;
    for (const Harmonic& hm : d.axes[i].harmonics) {
      const long double a = static_cast<long double>(hm.omega) * t;
      sum += hm.sin_amp * std::sin(a) + hm.cos_amp * std::cos(a);
    }
    b(i) = static_cast<double>(sum);
  }
  return b;
}

struct Errors {
  double vs_direct{0.0};            ///< max |recurrence - direct double sin/cos| / scale, over all stages
  double vs_reference{0.0};         ///< max |recurrence - long double| / scale (start stage)
  double direct_vs_reference{0.0};  ///< max |direct double - long double| / scale (start stage)
};

double RelativeMax(const Vec3& a, const Vec3& b, const Vec3& scale) {
  return (a - b).cwiseAbs().cwiseQuotient(scale).maxCoeff();
}

/// Steps k = 0 .. steps-1; the long double reference on every `stride`-th step.
Errors Measure(long steps, long stride) {
  const DisturbanceSpec d = ManyHarmonics();
  const Vec3 scale = Scale(d);
  DisturbanceGenerator stepper(d, kH);
  const DisturbanceGenerator direct(d, kH);
  Errors e;
  for (long k = 0; k < steps; ++k) {
    const StageDisturbance r = stepper.StagesAtStep(k);
    const StageDisturbance s = direct.Stages(static_cast<double>(k) * kH);
    e.vs_direct = std::max({e.vs_direct, RelativeMax(r.start, s.start, scale), RelativeMax(r.mid, s.mid, scale),
                            RelativeMax(r.end, s.end, scale)});
    if (k % stride == 0 || k % DisturbanceGenerator::kReanchorSteps == DisturbanceGenerator::kReanchorSteps - 1) {
      const Vec3 ref = Reference(d, static_cast<long double>(k) * static_cast<long double>(kH));
      e.vs_reference = std::max(e.vs_reference, RelativeMax(r.start, ref, scale));
      e.direct_vs_reference = std::max(e.direct_vs_reference, RelativeMax(s.start, ref, scale));
    }
  }
  std::printf("%ld steps: max error / amplitude: recurrence vs direct %.3g, recurrence vs long double %.3g, "
              "direct vs long double %.3g\n",
              steps, e.vs_direct, e.vs_reference, e.direct_vs_reference);
  return e;
}

TEST(DisturbanceRecurrence, AgreesWithDirectSinCosOverA300sRun) {
  const Errors e = Measure(30'000, 1);
  // A few ulps of the amplitude: the rotations' rounding over at most
  // kReanchorSteps steps plus the direct evaluation's own (|omega t| <= 900 rad).
  EXPECT_LT(e.vs_direct, 2e-13);
  EXPECT_LT(e.vs_reference, 2e-13);
}

TEST(DisturbanceRecurrence, ErrorDoesNotGrowOverAMillionSteps) {
  const Errors e = Measure(1'000'000, 97);
  // The direct double evaluation itself loses accuracy as |omega t| grows (its
  // argument's rounding, ~1e-16 |omega t|, up to ~3e-12 here); the recurrence,
  // anchored on it every kReanchorSteps steps, adds only its own bounded drift.
  EXPECT_LT(e.vs_reference, e.direct_vs_reference + 2e-13);
  // Against the direct evaluation it then differs by at most both errors.
  EXPECT_LT(e.vs_direct, 2.0 * e.direct_vs_reference + 2e-13);
  EXPECT_LT(e.direct_vs_reference, 2e-12);
}

TEST(DisturbanceRecurrence, AnchorsEqualTheDirectEvaluationBitForBit) {
  const DisturbanceSpec d = ManyHarmonics();
  DisturbanceGenerator stepper(d, kH);
  const DisturbanceGenerator direct(d, kH);
  for (long k = 0; k <= 3 * DisturbanceGenerator::kReanchorSteps; ++k) {
    const StageDisturbance r = stepper.StagesAtStep(k);
    if (k % DisturbanceGenerator::kReanchorSteps != 0) continue;
    const StageDisturbance s = direct.Stages(static_cast<double>(k) * kH);
    EXPECT_EQ(r.start, s.start) << k;
    EXPECT_EQ(r.mid, s.mid) << k;
    EXPECT_EQ(r.end, s.end) << k;
  }
  // A step out of order re-anchors too.
  EXPECT_EQ(stepper.StagesAtStep(12345).start, direct.Stages(12345 * kH).start);
}

}  // namespace
}  // namespace vt
