// The vessel functions that divide two quotients at a time (NominalDrift,
// NominalDriftJacobian, NominalDriftAndMassSolve) against the scalar formulas
// they replace: the same bits, for the paper's vessel and for one with
// coupling and quadratic damping (which takes the general path).
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>

#include "engine/vessel.h"

namespace vt {
namespace {

std::uint64_t Bits(double x) { return std::bit_cast<std::uint64_t>(x); }

void ExpectSameBits(const Vec3& a, const Vec3& b, const char* what) {
  for (int i = 0; i < 3; ++i) EXPECT_EQ(Bits(a(i)), Bits(b(i))) << what << " " << i << ": " << a(i) << " " << b(i);
}

// The element-wise formulas of the paper's diagonal model, one division each.
Vec3 ScalarDrift(const VesselParams& v, const Vec3& nu) {
  const double u = nu(0), vv = nu(1), r = nu(2);
  return Vec3((v.m22 * vv * r - v.d11 * u) / v.m11, (-v.m11 * u * r - v.d22 * vv - v.d23 * r) / v.m22,
              ((v.m11 - v.m22) * u * vv - v.d32 * vv - v.d33 * r) / v.m33);
}
Vec3 ScalarSolve(const VesselParams& v, const Vec3& f) { return Vec3(f(0) / v.m11, f(1) / v.m22, f(2) / v.m33); }

TEST(PairedDivision, PaperVesselDriftSolveAndJacobianAreTheScalarFormulasBitForBit) {
  const VesselParams v;  // cybership2
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 20000; ++trial) {
    const Vec3 nu(u(rng), u(rng), u(rng)), f(10 * u(rng), 10 * u(rng), 10 * u(rng));
    ExpectSameBits(NominalDrift(v, nu), ScalarDrift(v, nu), "drift");
    const DriftAndSolve q = NominalDriftAndMassSolve(v, nu, f);
    ExpectSameBits(q.drift, ScalarDrift(v, nu), "fused drift");
    ExpectSameBits(q.solved, ScalarSolve(v, f), "fused solve");
    ExpectSameBits(q.solved, MassSolve(v, f), "fused solve against MassSolve");
    const Mat3 j = NominalDriftJacobian(v, nu);
    // The analytic n of NominalDriftJacobian, each column through MassSolve.
    const double uu = nu(0), vv = nu(1), r = nu(2);
    Mat3 n;
    n << -v.d11, v.m22 * r, v.m22 * vv, -v.m11 * r, -v.d22, -v.m11 * uu - v.d23, (v.m11 - v.m22) * vv,
        (v.m11 - v.m22) * uu - v.d32, -v.d33;
    for (int c = 0; c < 3; ++c) ExpectSameBits(j.col(c), ScalarSolve(v, n.col(c)), "jacobian column");
    if (HasFailure()) return;
  }
}

TEST(PairedDivision, GeneralVesselTakesTheGeneralFormulas) {
  VesselParams v;
  v.m23 = 0.5;
  v.m32 = 0.4;
  v.d22q = 1.5;
  const Vec3 nu(0.3, -0.2, 0.1), f(1.0, -2.0, 0.5);
  const DriftAndSolve q = NominalDriftAndMassSolve(v, nu, f);
  ExpectSameBits(q.drift, NominalDrift(v, nu), "drift");
  ExpectSameBits(q.solved, MassSolve(v, f), "solve");
  // Coupled M: the solve is no longer element-wise.
  EXPECT_NE(Bits(q.solved(1)), Bits(f(1) / v.m22));
}

}  // namespace
}  // namespace vt
