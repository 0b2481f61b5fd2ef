// The two TLC loops, eqs. (16)-(35), and the pseudo-differentiator.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>

#include "engine/tlc/kinematic_loop.h"
#include "engine/tlc/kinetic_loop.h"
#include "engine/tlc/pseudo_differentiator.h"

namespace vt::tlc {
namespace {

constexpr double kH = 0.01;

PdSpectrum Spectrum(double w, double xi, DampingRule rule = DampingRule::kStandard) {
  return PdSpectrum::FromBandwidth(Vec3(w, 1.3 * w, 0.7 * w), Vec3(xi, xi, 1.2 * xi), rule);
}

TEST(KinematicLoop, ClosedLoopMatrixEqualsTheDesiredSpectrumForRandomNominalStates) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  const PdSpectrum spectrum = Spectrum(1.0, 0.8);
  for (int i = 0; i < 200; ++i) {
    const double psi = 3.0 * u(rng);
    const Vec3 nu_bar(u(rng), u(rng), u(rng));
    const Mat3 a1 = KinematicLoop::A1(psi, nu_bar), b1 = KinematicLoop::B1(psi);
    const KinematicLoop::Gains g = KinematicLoop::PiGains(a1, b1, spectrum);
    EXPECT_LT((AugmentedClosedLoop(a1, b1, g.kp, g.ki) - spectrum.Desired()).cwiseAbs().maxCoeff(), 1e-10);
  }
}

TEST(KinematicLoop, CommandEqualsTheMatrixGainsOfEquation25) {
  // Command() applies K_P1 and K_I1 for their structure; the matrices of
  // PiGains give the same nu_tilde up to rounding, with a non-zero integral.
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  KinematicLoop::Params p;
  p.omega = Vec3(0.7, 1.1, 0.4);
  p.xi = Vec3(0.9, 1.4, 2.0);
  KinematicLoop loop(p);
  loop.Reset();
  for (int i = 0; i < 200; ++i) {
    const Vec3 eta(u(rng), u(rng), u(rng)), eta_f(u(rng), u(rng), u(rng)), eta_f_dot(u(rng), u(rng), u(rng));
    const Vec3 integral = loop.telemetry().integral;
    loop.Command(eta, eta_f, eta_f_dot);
    const KinematicLoop::Telemetry& t = loop.telemetry();
    const Mat3 b1 = KinematicLoop::B1(eta_f(2));
    const KinematicLoop::Gains g = KinematicLoop::PiGains(KinematicLoop::A1(eta_f(2), t.nu_bar), b1, loop.spectrum());
    EXPECT_LT((t.nu_bar - b1.transpose() * eta_f_dot).norm(), 1e-14);
    EXPECT_LT((t.nu_tilde - (-g.kp * t.error - g.ki * integral)).norm(), 1e-13 * (1.0 + t.nu_tilde.norm()));
    loop.Advance(kH * 10, false);
  }
}

TEST(KinematicLoop, A1IsTheJacobianOfTheKinematicsAlongTheNominal) {
  // d/dpsi of J(psi) nu_bar at psi_d*, the only non-zero column of (19)'s A1.
  const double psi = 0.7, eps = 1e-6;
  const Vec3 nu_bar(0.3, -0.2, 0.05);
  const Vec3 fd = (RotationJ(psi + eps) * nu_bar - RotationJ(psi - eps) * nu_bar) / (2 * eps);
  EXPECT_LT((KinematicLoop::A1(psi, nu_bar).col(2) - fd).norm(), 1e-8);
}

TEST(KinematicLoop, CommandIsTheNominalInverseWithoutErrorAndWrapsTheHeadingError) {
  KinematicLoop loop;
  loop.Reset();
  const Vec3 eta_f(1.0, 2.0, 0.4), eta_f_dot(0.05, -0.02, 0.02);
  const Vec3 nu = loop.Command(eta_f, eta_f, eta_f_dot);
  EXPECT_LT((nu - RotationJ(0.4).transpose() * eta_f_dot).norm(), 1e-15);  // (16), (26)
  loop.Command(eta_f + Vec3(0, 0, 2 * std::numbers::pi + 0.1), eta_f, eta_f_dot);
  EXPECT_NEAR(loop.telemetry().error(2), 0.1, 1e-12);
}

TEST(KineticLoop, ClosedLoopMatrixEqualsTheDesiredSpectrumForRandomNominalStates) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  KineticLoop::Params p;
  p.omega = Vec3(4.0, 3.0, 5.0);
  p.xi = Vec3(1.0, 0.7, 1.3);
  const KineticLoop loop(p, VesselParams{});
  for (int i = 0; i < 200; ++i) {
    const Vec3 nu_c(u(rng), u(rng), u(rng));
    const Mat3 a2 = loop.A2(nu_c);
    const KineticLoop::Gains g = loop.PiGains(a2);
    EXPECT_LT((AugmentedClosedLoop(a2, loop.B2(), g.kp, g.ki) - loop.spectrum().Desired()).cwiseAbs().maxCoeff(),
              1e-10);
  }
}

TEST(KineticLoop, LawEqualsTheMatrixGainsOfEquation34) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  KineticLoop::Params p;
  p.omega = Vec3(4.0, 3.0, 5.0);
  p.xi = Vec3(1.0, 0.7, 1.3);
  KineticLoop loop(p, VesselParams{});
  loop.Reset();
  const Mat3 m = MassMatrix(VesselParams{});
  for (int i = 0; i < 200; ++i) {
    const Vec3 nu(u(rng), u(rng), u(rng)), nu_c(u(rng), u(rng), u(rng)), nu_c_dot(u(rng), u(rng), u(rng));
    const Vec3 integral = loop.telemetry().integral;
    const Vec3 tau_k = loop.Law(nu, nu_c, nu_c_dot);
    const KineticLoop::Gains g = loop.PiGains(loop.A2(nu_c));
    const Vec3 tau_bar = m * (nu_c_dot - NominalDrift(VesselParams{}, nu_c));
    const Vec3 expected = tau_bar - g.kp * (nu - nu_c) - g.ki * integral;
    EXPECT_LT((tau_k - expected).norm(), 1e-12 * (1.0 + expected.norm()));
    loop.Advance(kH * 10, Vec3::Zero());
  }
}

TEST(KineticLoop, A2EqualsAFiniteDifferenceJacobianOfF1AtTheNominal) {
  const VesselParams v;
  const KineticLoop loop(KineticLoop::Params{}, v);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vec3 tau_bar(3.0, -2.0, 1.0);
  const Mat3 m_inv = MassMatrix(v).inverse();
  auto f = [&](const Vec3& nu) { return Vec3(NominalDrift(v, nu) + m_inv * tau_bar); };
  for (int i = 0; i < 50; ++i) {
    const Vec3 nu_c(u(rng), u(rng), u(rng));
    Mat3 fd;
    const double eps = 1e-6;
    for (int j = 0; j < 3; ++j) {
      Vec3 d = Vec3::Zero();
      d(j) = eps;
      fd.col(j) = (f(nu_c + d) - f(nu_c - d)) / (2 * eps);
    }
    EXPECT_LT((loop.A2(nu_c) - fd).cwiseAbs().maxCoeff(), 1e-6);
  }
}

TEST(PdSpectrum, EigenvaluesAreThePdEigenvaluesOnlyWithTheStandardRule) {
  const double w = 2.0, xi = 0.6;
  for (DampingRule rule : {DampingRule::kStandard, DampingRule::kAsPrinted}) {
    const PdSpectrum s = PdSpectrum::FromBandwidth(Vec3::Constant(w), Vec3::Constant(xi), rule);
    const Eigen::EigenSolver<Mat6> es(s.Desired());
    const double expected_re = rule == DampingRule::kStandard ? -xi * w : -xi * w / 2;
    for (int i = 0; i < 6; ++i) {
      EXPECT_NEAR(es.eigenvalues()(i).real(), expected_re, 1e-9);
      EXPECT_NEAR(std::abs(es.eigenvalues()(i)), w, 1e-9);  // |rho| = w either way
    }
  }
}

TEST(PseudoDifferentiator, RampGivesItsSlopeAfterTheTransient) {
  PseudoDifferentiator pd({4.0});
  const Vec3 slope(0.3, -1.0, 2.0);
  pd.Reset(kH, Vec3::Zero());
  Vec3 y = Vec3::Zero();
  for (long k = 0; k <= 1000; ++k) {  // 10 s = 40 time constants
    const Vec3 u = slope * (k * kH);
    y = pd.Output(u);
    pd.Advance(u);
  }
  EXPECT_LT((y - slope).norm(), 1e-9);
  // Constant input: zero to rounding (it starts at rest on its first input).
  PseudoDifferentiator still({4.0});
  still.Reset(kH, Vec3(1, 2, 3));
  for (int k = 0; k < 10; ++k) {
    EXPECT_LT(still.Output(Vec3(1, 2, 3)).norm(), 1e-12);
    still.Advance(Vec3(1, 2, 3));
  }
}

TEST(PseudoDifferentiator, SinusoidGainMatchesKsOverSPlusK) {
  const double k = 4.0, w = 2.0;
  PseudoDifferentiator pd({k});
  pd.Reset(kH, Vec3::Zero());
  double peak = 0.0;
  for (long i = 0; i <= 3000; ++i) {
    const double t = i * kH;
    const Vec3 u = Vec3::Constant(std::sin(w * t));
    const double y = pd.Output(u)(0);
    pd.Advance(u);
    if (t > 20.0) peak = std::max(peak, std::abs(y));
  }
  const double expected = std::abs(std::complex<double>(0, k * w) / std::complex<double>(k, w));
  EXPECT_NEAR(peak, expected, 1e-3 * expected);
}

}  // namespace
}  // namespace vt::tlc
