// tlc on the paper's cases with the default gains (docs/model.md, "Table 2"):
// bounded, accurate, estimating, better than pid; the schema and its rules.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "engine/config_error.h"
#include "engine/controller_registry.h"
#include "engine/simulator.h"
#include "engine/tlc/tlc_controller.h"
#include "engine/tlc/tuning_rules.h"

namespace vt {
namespace {

SimResult Simulated(const std::string& scenario, const std::string& controller = "tlc",
              std::map<std::string, double> params = {}) {
  auto ctl = MakeController({controller, std::move(params), {}});
  return Simulate(FindScenario(scenario), *ctl);
}

double Sum(const Axis3& a) { return a[0] + a[1] + a[2]; }

// The faithful reference filter (the default): lag_comp = ref_bypass = 0, stated
// so that these figures stay what they say if a default changes.
const std::map<std::string, double> kFaithful = {{"lag_comp", 0}, {"ref_bypass", 0}};

// RMS over t >= t0 of (estimate - truth) of the lumped uncertainty, per axis:
// the ESO's d_hat plus the NN's v_n against the true d + theta F1.
Vec3 LumpedEstimateRms(const Record& r, double t0) {
  Vec3 sum = Vec3::Zero();
  long n = 0;
  for (size_t i = 0; i < r.samples; ++i) {
    if (r[kT][i] < t0) continue;
    for (int a = 0; a < 3; ++a) {
      const double est = r[static_cast<Channel>(kDhat1 + a)][i] + r[static_cast<Channel>(kXihat1 + a)][i];
      const double truth = r[static_cast<Channel>(kD1 + a)][i] + r[static_cast<Channel>(kXi1 + a)][i];
      sum(a) += (est - truth) * (est - truth);
    }
    ++n;
  }
  return (sum / static_cast<double>(n)).cwiseSqrt();
}

Vec3 Rms(const Record& r, Channel first, double t0) {
  Vec3 sum = Vec3::Zero();
  long n = 0;
  for (size_t i = 0; i < r.samples; ++i) {
    if (r[kT][i] < t0) continue;
    for (int a = 0; a < 3; ++a) sum(a) += r[static_cast<Channel>(first + a)][i] * r[static_cast<Channel>(first + a)][i];
    ++n;
  }
  return (sum / static_cast<double>(n)).cwiseSqrt();
}

void ExpectBoundedAndAccurate(const SimResult& r) {
  EXPECT_FALSE(r.metrics.diverged);
  EXPECT_TRUE(r.final_state.allFinite());
  for (size_t i = 0; i < r.record.samples; ++i) {
    for (Channel c : {kU, kV, kR, kZeta1, kPhiHat, kOmegaHat1}) ASSERT_TRUE(std::isfinite(r.record[c][i]));
    ASSERT_LT(std::abs(r.record[kU][i]) + std::abs(r.record[kV][i]), 2.0) << "t = " << r.record[kT][i];
  }
  // Required: below 0.05 m and 0.05 rad after 60 s. Measured: 1.0e-3 m (x, y)
  // and 4.1e-4 rad (psi), nearly all of it the NTD's lag.
  EXPECT_LT(r.metrics.max_error_after_settle[0], 1.2e-3);
  EXPECT_LT(r.metrics.max_error_after_settle[1], 1.2e-3);
  EXPECT_LT(r.metrics.max_error_after_settle[2], 5e-4);
}

// Bounded, accurate, and the lumped estimate's RMS error after 60 s below
// `max_rms` per axis and below 2.5 % of the disturbance's own RMS.
void ExpectClosedLoopOn(const std::string& scenario, const Vec3& max_rms) {
  const SimResult r = Simulated(scenario);
  ExpectBoundedAndAccurate(r);
  const Vec3 rms = LumpedEstimateRms(r.record, 60.0);
  const Vec3 size = Rms(r.record, kD1, 60.0);
  for (int a = 0; a < 3; ++a) {
    EXPECT_LT(rms(a), max_rms(a)) << scenario << " axis " << a;
    EXPECT_LT(rms(a), 0.025 * size(a)) << scenario << " axis " << a;
  }
}

TEST(TlcClosedLoop, PaperCase1IsBoundedAccurateAndEstimatesTheLumpedDisturbance) {
  // Measured RMS errors [2.0e-4, 3.7e-4, 1.1e-3] m/s^2 against d of RMS [0.021, 0.016, 0.186].
  ExpectClosedLoopOn("paper-case1", Vec3(3e-4, 5e-4, 1.5e-3));
}

TEST(TlcClosedLoop, PaperCase2IsBoundedAccurateAndEstimatesTheLumpedDisturbance) {
  // Measured RMS errors [2.0e-3, 3.7e-3, 1.1e-2] m/s^2 against d of RMS [0.21, 0.16, 1.86].
  ExpectClosedLoopOn("paper-case2", Vec3(3e-3, 5e-3, 1.5e-2));
}

TEST(TlcClosedLoop, ItaeMatchesTheMeasuredFiguresOfDocsReproduction) {
  // docs/reproduction.md: against eta_d the NTD's two-sample lag dominates.
  const Metrics c1 = Simulated("paper-case1", "tlc", kFaithful).metrics;
  const Metrics c2 = Simulated("paper-case2", "tlc", kFaithful).metrics;
  const double measured1[3] = {27.61, 31.44, 18.21}, filtered1[3] = {0.583, 0.709, 0.323};
  const double measured2[3] = {28.14, 40.71, 18.47}, filtered2[3] = {1.931, 10.65, 1.584};
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(c1.itae[a], measured1[a], 0.02 * measured1[a]) << a;
    EXPECT_NEAR(c1.itae_vs_filtered[a], filtered1[a], 0.05 * filtered1[a]) << a;
    EXPECT_NEAR(c2.itae[a], measured2[a], 0.02 * measured2[a]) << a;
    EXPECT_NEAR(c2.itae_vs_filtered[a], filtered2[a], 0.05 * filtered2[a]) << a;
  }
}

TEST(TlcClosedLoop, FaithfulDefaultsBeatPidInCase2ButTheNtdLagLosesCase1) {
  // pid has tlc's bandwidths (engine/controllers/bandwidth_rule.h) and tracks the
  // analytic eta_d with no lag. Measured ITAE sums: case 1 tlc 77.26 against
  // pid 22.01, case 2 tlc 87.32 against pid 210.7. tlc's loop error
  // (against eta_d*) is 1.61 and 14.16: the NTD's two-sample lag alone costs
  // tlc case 1 (docs/reproduction.md).
  const Metrics t1 = Simulated("paper-case1", "tlc", kFaithful).metrics;
  const Metrics t2 = Simulated("paper-case2", "tlc", kFaithful).metrics;
  const double pid1 = Sum(Simulated("paper-case1", "pid").metrics.itae);
  const double pid2 = Sum(Simulated("paper-case2", "pid").metrics.itae);
  EXPECT_LT(Sum(t2.itae), 0.5 * pid2);
  EXPECT_GT(Sum(t1.itae), 3.0 * pid1);
  EXPECT_LT(Sum(t1.itae_vs_filtered), 0.1 * pid1);
  EXPECT_LT(Sum(t2.itae_vs_filtered), 0.1 * pid2);
}

TEST(TlcClosedLoop, WithLagCompensationBeatsPidInBothCases) {
  // Measured ITAE sums with lag_comp = 1: 1.614 (case 1) and 14.18 (case 2).
  for (const char* scenario : {"paper-case1", "paper-case2"}) {
    const double tlc = Sum(Simulated(scenario, "tlc", {{"lag_comp", 1}}).metrics.itae);
    const double pid = Sum(Simulated(scenario, "pid").metrics.itae);
    EXPECT_LT(tlc, 0.1 * pid) << scenario << ": tlc " << tlc << ", pid " << pid;
  }
}

TEST(TlcClosedLoop, TwoRunsAreBitIdentical) {
  const SimResult a = Simulated("paper-case2"), b = Simulated("paper-case2");
  for (int c = 0; c < kChannelCount; ++c) {
    ASSERT_EQ(0, std::memcmp(a.record[static_cast<Channel>(c)].data(), b.record[static_cast<Channel>(c)].data(),
                             a.record.samples * sizeof(double)))
        << ChannelNames()[c];
  }
}

TEST(TlcClosedLoop, TelemetryIsRecorded) {
  const SimResult r = Simulated("paper-case2", "tlc", kFaithful);
  const Record& rec = r.record;
  // eta_d* starts on eta_d and is the two-sample-delayed reference afterwards.
  EXPECT_EQ(rec[kXf][0], rec[kXd][0]);
  EXPECT_NEAR(rec[kXf][5000], rec[kXd][4998], 1e-12);
  EXPECT_GT(Rms(rec, kUc, 0.0).norm(), 0.0);     // nu*
  EXPECT_GT(Rms(rec, kDhat1, 60.0).norm(), 0.1);  // d_hat
  EXPECT_GT(Rms(rec, kZeta1, 0.0).norm(), 0.0);  // zeta moved during the saturated start
  double phi_max = 0.0, omega_max = 0.0;
  for (size_t i = 0; i < rec.samples; ++i) {
    phi_max = std::max(phi_max, rec[kPhiHat][i]);
    omega_max = std::max(omega_max, rec[kOmegaHat2][i]);
  }
  EXPECT_GT(phi_max, 0.0);
  EXPECT_GT(omega_max, 0.0);
}

/// min over the pairs of tlc's kinetic_bandwidth_ratio rule (its registry entry) of omega_2j / omega_1j.
double MinBandwidthRatio(const ParamValues& values) {
  const std::vector<RatioRule>& rules = FindController("tlc").ratio_rules;
  EXPECT_EQ(rules.size(), 1u);
  EXPECT_EQ(rules.at(0).name, "kinetic_bandwidth_ratio");
  EXPECT_EQ(rules.at(0).pairs.size(), 3u);
  double ratio = std::numeric_limits<double>::infinity();
  for (const auto& [kinetic, kinematic] : rules.at(0).pairs) {
    EXPECT_EQ(kinetic.substr(0, 7), "omega_2");
    EXPECT_EQ(kinematic.substr(0, 7), "omega_1");
    ratio = std::min(ratio, values.Get(kinetic) / values.Get(kinematic));
  }
  return ratio;
}

TEST(TlcSchema, DefaultsObeyTheBandwidthRuleOfSectionVA) {
  const ParamValues defaults = ParamValues::Resolve(TlcController::Schema(), {});
  EXPECT_GE(MinBandwidthRatio(defaults), tlc::kMinBandwidthRatio);
  EXPECT_DOUBLE_EQ(MinBandwidthRatio(defaults), 4.0);
  const ParamValues slow = ParamValues::Resolve(TlcController::Schema(), {{"omega_22", 2.0}});
  EXPECT_LT(MinBandwidthRatio(slow), tlc::kMinBandwidthRatio);
  EXPECT_DOUBLE_EQ(MinBandwidthRatio(slow), 2.0);
}

TEST(TlcSchema, EveryParameterIsDocumentedWithBoundsAndLogScaleOnlyOnPositiveRanges) {
  const ParamSchema s = TlcController::Schema();
  EXPECT_GE(s.size(), 40u);
  for (const ParamSpec& p : s) {
    EXPECT_FALSE(p.doc.empty()) << p.name;
    EXPECT_LE(p.min, p.default_value) << p.name;
    EXPECT_GE(p.max, p.default_value) << p.name;
    if (p.log_scale) {
      EXPECT_GT(p.min, 0.0) << p.name;
    }
  }
  for (const char* name : {"omega_11", "xi_23", "beta1", "gamma1", "kappa", "gamma2", "gamma", "k_zeta", "k_s",
                           "sigma", "r1", "h1", "ntd", "eso", "nn", "robust", "aux"}) {
    EXPECT_NE(FindParam(s, name), nullptr) << name;
  }
}

TEST(TlcSchema, SwitchesAndCountsRejectFractionsNamingTheField) {
  auto field = [](std::map<std::string, double> p) {
    try {
      MakeController({"tlc", std::move(p), {}});
    } catch (const ConfigError& e) {
      return e.field();
    }
    return std::string("<no error>");
  };
  EXPECT_EQ(field({{"eso", 0.5}}), "params.eso");
  EXPECT_EQ(field({{"nn_nodes", 2.5}}), "params.nn_nodes");
  EXPECT_EQ(field({{"beta1", -1.0}}), "params.beta1");
  EXPECT_EQ(field({{"omega_11", std::nan("")}}), "params.omega_11");
}

}  // namespace
}  // namespace vt
