// The auxiliary anti-saturation system of eq. (42) and u_s of (43).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/tlc/auxiliary_system.h"

namespace vt::tlc {
namespace {

constexpr double kH = 0.01;

TEST(AuxiliarySystem, WithoutSaturationZetaStaysZeroAndUsIsZero) {
  AuxiliarySystem aux;
  aux.Reset();
  for (int k = 0; k < 10000; ++k) aux.Advance(Vec3::Zero(), Vec3(0.3, -0.1, 0.2), kH);
  EXPECT_EQ(aux.zeta(), Vec3::Zero());
  EXPECT_EQ(aux.Output(), Vec3::Zero());
}

TEST(AuxiliarySystem, UnderSaturationUsPullsTheCommandBackTowardsTheLimit) {
  const double sigma = 0.01;
  AuxiliarySystem aux({1.0, 1.0, sigma, AuxiliarySystem::BallMode::kLeave});
  aux.Reset();
  // tau_o = (14, -13, 4) against |tau| <= 10: dtau = tau - tau_o = (-4, 3, 0).
  const Vec3 tau_o(14.0, -13.0, 4.0), tau(10.0, -10.0, 4.0), dtau = tau - tau_o;
  double max_norm = 0.0;
  Vec3 mean_us = Vec3::Zero();
  for (int k = 0; k < 500; ++k) {
    aux.Advance(dtau, Vec3(-0.01, 0.01, 0.0), kH);
    max_norm = std::max(max_norm, aux.zeta().norm());
    mean_us += aux.Output() / 500.0;
  }
  EXPECT_LT(mean_us(0), 0.0);  // lowers tau_o,1 > tau_max
  EXPECT_GT(mean_us(1), 0.0);  // raises tau_o,2 < tau_min
  EXPECT_EQ(mean_us(2), 0.0);
  EXPECT_NEAR(mean_us(0) / mean_us(1), dtau(0) / dtau(1), 1e-9);  // along dtau
  // But it stays small: S / ||zeta||^2 >= ||dtau||^2 / (2 ||zeta||^2) throws
  // zeta back whenever it leaves the ball, so ||zeta|| <= sigma + h ||dtau||
  // (measured) and u_s is of the order K_s sigma, not K_s dtau.
  EXPECT_LE(max_norm, sigma + kH * dtau.norm());
  EXPECT_GT(max_norm, sigma);
}

TEST(AuxiliarySystem, AfterSaturationEndsZetaReturnsIntoTheSigmaBall) {
  const double k_zeta = 1.0, sigma = 0.01;
  AuxiliarySystem aux({k_zeta, 1.0, sigma, AuxiliarySystem::BallMode::kLeave});
  aux.Reset();
  aux.Advance(Vec3(-400.0, 300.0, 0.0), Vec3::Zero(), kH);  // one sample far beyond the limits
  const double start = aux.zeta().norm();
  ASSERT_GT(start, 4 * sigma);
  int steps = 0;
  while (aux.zeta().norm() >= sigma && steps < 100000) {
    aux.Advance(Vec3::Zero(), Vec3::Zero(), kH);
    ++steps;
  }
  // Outside the ball with dtau = 0 the implicit step decays by 1 / (1 + h K_zeta)
  // a sample, i.e. at ln(1 + h K_zeta) / h = 0.995 K_zeta.
  const double rate = std::log(1.0 + kH * k_zeta) / kH;
  EXPECT_NEAR(steps * kH, std::log(start / sigma) / rate, kH);
  for (int k = 0; k < 1000; ++k) aux.Advance(Vec3::Zero(), Vec3::Zero(), kH);
  EXPECT_LT(aux.zeta().norm(), sigma * std::exp(-k_zeta * 9.9));  // and on to 0 inside
}

TEST(AuxiliarySystem, AsPrintedTheBallFreezesZetaAtZero) {
  AuxiliarySystem aux({1.0, 1.0, 0.01, AuxiliarySystem::BallMode::kFrozen});
  aux.Reset();
  for (int k = 0; k < 1000; ++k) aux.Advance(Vec3(-4.0, 3.0, 1.0), Vec3(0.1, 0.1, 0.1), kH);
  EXPECT_EQ(aux.zeta(), Vec3::Zero());
}

TEST(AuxiliarySystem, StiffTermAtTheBallEdgeCannotBlowUpOrFlipSign) {
  const double sigma = 0.01;
  AuxiliarySystem aux({1.0, 1.0, sigma, AuxiliarySystem::BallMode::kLeave});
  aux.Reset();
  // Leave the ball just barely, then hit it with an enormous S / ||zeta||^2.
  while (aux.zeta().norm() <= sigma) aux.Advance(Vec3(0.1, 0, 0), Vec3::Zero(), kH);
  const Vec3 before = aux.zeta();
  const Vec3 dtau(1e6, -1e6, 1e6), e2(1e3, 1e3, 1e3);
  aux.Advance(dtau, e2, kH);
  const Vec3 after = aux.zeta();
  ASSERT_TRUE(after.allFinite());
  EXPECT_LE(after.norm(), (before + kH * dtau).norm());
  // Explicit Euler would give ||zeta|| ~ h S / ||zeta|| ~ 1e13 here.
  EXPECT_LT(after.norm(), 1.0);
}

}  // namespace
}  // namespace vt::tlc
