// P2 (46), the reduced-order ESO (36), the MLP network (38)-(39) and the
// adaptive robust term (40)-(41), each alone.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/plant.h"
#include "engine/rk4.h"
#include "engine/tlc/lyapunov.h"
#include "engine/tlc/mlp_network.h"
#include "engine/tlc/pd_spectrum.h"
#include "engine/tlc/reduced_eso.h"
#include "engine/tlc/robust_term.h"

namespace vt::tlc {
namespace {

constexpr double kH = 0.01;

void ExpectLyapunovSolution(const Mat6& a, const Mat6& q) {
  const Mat6 p = SolveLyapunov(a, q);
  EXPECT_LT((a.transpose() * p + p * a + q).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((p - p.transpose()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat6>(p).eigenvalues().minCoeff(), 0.0);
}

TEST(Lyapunov, P2SolvesTheEquationForTheKineticClosedLoopAndIsPositiveDefinite) {
  const PdSpectrum s = PdSpectrum::FromBandwidth(Vec3(4, 4, 4), Vec3(1, 1, 1), DampingRule::kStandard);
  ExpectLyapunovSolution(s.Desired(), Mat6::Identity());
  const PdSpectrum t = PdSpectrum::FromBandwidth(Vec3(0.5, 3, 20), Vec3(0.3, 1, 2), DampingRule::kStandard);
  ExpectLyapunovSolution(t.Desired(), 7.0 * Mat6::Identity());
}

TEST(Lyapunov, WorksForAFullRandomHurwitzMatrix) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  Mat6 b;
  for (int i = 0; i < 36; ++i) b.data()[i] = n(rng);
  const double shift = Eigen::EigenSolver<Mat6>(b).eigenvalues().real().maxCoeff() + 0.5;
  ExpectLyapunovSolution(b - shift * Mat6::Identity(), Mat6::Identity());
}

TEST(Lyapunov, RejectsASingularEquation) {
  Mat6 a = -Mat6::Identity();
  a(0, 0) = 0.0;  // eigenvalue 0: lambda_i + lambda_j = 0
  EXPECT_THROW(SolveLyapunov(a, Mat6::Identity()), std::invalid_argument);
}

// The nominal plant with a constant disturbance d; phi is exact (no unmodeled
// part) and nearly constant over a sample: tau = -M d holds nu close to nu(0),
// so the test sees the observer, not the sampling of a fast-changing F1.
struct EsoRun {
  double error_at_1_over_beta;
  double error_at_5_over_beta;
};

EsoRun RunEso(double beta1, const Vec3& d) {
  Plant plant;
  const Vec3 tau = -MassMatrix(plant.vessel) * d;
  const Mat3 m_inv = MassMatrix(plant.vessel).inverse();
  ReducedEso eso({beta1});
  Vec3 nu(0.2, 0.05, 0.02);
  eso.Reset(kH, nu);
  EsoRun out{};
  const long n1 = std::lround(1.0 / beta1 / kH), n5 = std::lround(5.0 / beta1 / kH);
  for (long k = 0; k <= n5; ++k) {
    const double err = (eso.Estimate(nu) - d).norm() / d.norm();
    if (k == n1) out.error_at_1_over_beta = err;
    if (k == n5) out.error_at_5_over_beta = err;
    const Vec3 phi = NominalDrift(plant.vessel, nu) + m_inv * tau;
    eso.Advance(nu, phi);
    nu = Rk4Step([&](double, const Vec3& v) { return Vec3(NominalDrift(plant.vessel, v) + m_inv * tau + d); }, 0.0,
                 nu, kH);
  }
  return out;
}

TEST(ReducedEso, ConvergesToAConstantDisturbanceAtRateBeta1) {
  const Vec3 d(0.3, -0.2, 0.5);
  for (double beta1 : {2.0, 5.0, 20.0}) {
    const EsoRun r = RunEso(beta1, d);
    EXPECT_LT(r.error_at_5_over_beta, 0.01) << beta1;             // e^-5 = 0.0067
    EXPECT_NEAR(r.error_at_1_over_beta, std::exp(-1.0), 0.01) << beta1;  // the rate is beta1
  }
}

TEST(MlpNetwork, CompensationFollowsPsiAndPhiHatStaysNonNegativeAndDecaysAtKappaGamma1) {
  MlpNetwork nn({2.0, 0.05, 5, 1.0, 1.0});
  nn.Reset(kH);
  const Vec3 z(0.1, 0.0, 0.02);
  const double theta_sq = nn.BasisNormSquared(z);
  EXPECT_GT(theta_sq, 0.0);
  EXPECT_LE(theta_sq, 5.0);
  const Vec3 psi(0.3, -0.1, 0.2);
  for (int k = 0; k < 100; ++k) nn.Advance(psi, theta_sq);
  const double phi = nn.phi_hat();
  EXPECT_GT(phi, 0.0);
  const Vec3 v = nn.Compensation(psi, theta_sq);
  EXPECT_NEAR(v.dot(psi) / (v.norm() * psi.norm()), 1.0, 1e-12);  // along Psi3^T
  EXPECT_NEAR(v.norm(), 0.5 * phi * theta_sq * psi.norm(), 1e-12);
  for (int k = 0; k < 1000; ++k) nn.Advance(Vec3::Zero(), theta_sq);  // 10 s without error
  EXPECT_NEAR(nn.phi_hat(), phi * std::exp(-0.05 * 2.0 * 10.0), 1e-12);
}

TEST(MlpNetwork, BasisIsOneAtTheCentreOfASingleNode) {
  MlpNetwork nn({1.0, 0.01, 1, 0.0, 0.5});
  EXPECT_DOUBLE_EQ(nn.BasisNormSquared(Vec3::Zero()), 1.0);
  EXPECT_NEAR(nn.BasisNormSquared(Vec3(0.5, 0, 0)), std::exp(-1.0), 1e-15);
}

TEST(RobustTerm, GainGrowsToPsiOverGammaAndActsAlongSgnPsi) {
  RobustTerm sgn({2.0, 0.5, 0.0});
  sgn.Reset(kH);
  const Vec3 psi(0.4, -0.2, 0.0);
  for (int k = 0; k < 3000; ++k) sgn.Advance(psi);  // 30 s, rate Gamma2 gamma = 1/s
  EXPECT_LT((sgn.omega_hat() - psi.cwiseAbs() / 0.5).norm(), 1e-9);
  const Vec3 v = sgn.Output(psi);
  EXPECT_DOUBLE_EQ(v(0), sgn.omega_hat()(0));
  EXPECT_DOUBLE_EQ(v(1), -sgn.omega_hat()(1));
  EXPECT_DOUBLE_EQ(v(2), 0.0);
  RobustTerm layer({2.0, 0.5, 0.1});
  layer.Reset(kH);
  for (int k = 0; k < 3000; ++k) layer.Advance(psi);
  EXPECT_NEAR(layer.Output(psi)(1), -layer.omega_hat()(1) * std::tanh(2.0), 1e-12);
  EXPECT_GE(layer.omega_hat().minCoeff(), 0.0);
}

}  // namespace
}  // namespace vt::tlc
