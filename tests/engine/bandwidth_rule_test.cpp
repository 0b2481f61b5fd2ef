// The fairness rule of the study: every baseline's default gains come from
// tlc's default bandwidths (docs/controllers.md), checked on the schemas.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/controller_registry.h"
#include "engine/controllers/bandwidth_rule.h"
#include "engine/scenario.h"

namespace vt {
namespace {

double Default(const std::string& controller, const std::string& param) {
  const ParamSpec* p = FindParam(FindController(controller).schema, param);
  if (p == nullptr) throw std::logic_error(controller + " has no " + param);
  return p->default_value;
}

std::string N(int j) { return std::to_string(j + 1); }

TEST(BandwidthRule, IsReadFromTlcDefaults) {
  const StudyBandwidths& b = TlcDefaultBandwidths();
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(b.w1[j], Default("tlc", "omega_1" + N(j)));
    EXPECT_EQ(b.xi1[j], Default("tlc", "xi_1" + N(j)));
    EXPECT_EQ(b.w2[j], Default("tlc", "omega_2" + N(j)));
    EXPECT_EQ(b.xi2[j], Default("tlc", "xi_2" + N(j)));
  }
  EXPECT_EQ(b.k_pd, Default("tlc", "k_pd"));
}

TEST(BandwidthRule, BacksteppingGetsTlcsKinematicPolynomialAndKineticBandwidth) {
  const StudyBandwidths& b = TlcDefaultBandwidths();
  for (int j = 0; j < 3; ++j) {
    // z0'' + K1 z0' + KI z0 = 0 is s^2 + 2 xi1 w1 s + w1^2.
    EXPECT_DOUBLE_EQ(Default("backstepping", "k1_" + N(j)), 2.0 * b.xi1[j] * b.w1[j]);
    EXPECT_DOUBLE_EQ(Default("backstepping", "ki_" + N(j)), b.w1[j] * b.w1[j]);
    EXPECT_DOUBLE_EQ(Default("backstepping", "k2_" + N(j)), b.w2[j]);
  }
}

TEST(BandwidthRule, AdsmcGetsBothBandwidthsAndThePseudoDifferentiatorsFilter) {
  const StudyBandwidths& b = TlcDefaultBandwidths();
  for (int j = 0; j < 3; ++j) {
    EXPECT_DOUBLE_EQ(Default("adsmc", "k1_" + N(j)), b.w1[j]);
    EXPECT_DOUBLE_EQ(Default("adsmc", "k2_" + N(j)), b.w2[j]);
  }
  EXPECT_DOUBLE_EQ(Default("adsmc", "t_f"), 1.0 / b.k_pd);
}

TEST(BandwidthRule, AdsmcBoundaryLayerHoldsItsLinearGainAtOneOverTheStudyStep) {
  const VesselParams v;
  const double m[3] = {v.m11, v.m22, v.m33};
  const double h = FindScenario("paper-case1").h;
  for (int j = 0; j < 3; ++j) {
    const double layer_bandwidth = Default("adsmc", "kmax_" + N(j)) / (Default("adsmc", "phi_" + N(j)) * m[j]);
    EXPECT_NEAR(layer_bandwidth * h, 1.0, 1e-12) << "axis " << j;
  }
}

TEST(BandwidthRule, PidClosedLoopHasTheKinematicPoleAndTheKineticPair) {
  const StudyBandwidths& b = TlcDefaultBandwidths();
  const VesselParams v;
  const double m[3] = {v.m11, v.m22, v.m33}, d[3] = {v.d11, v.d22, v.d33};
  for (int j = 0; j < 3; ++j) {
    const double kp = Default("pid", "kp_" + N(j)), ki = Default("pid", "ki_" + N(j)),
                 kd = Default("pid", "kd_" + N(j));
    // p(s) = m s^3 + (d + kd) s^2 + kp s + ki, the nominal decoupled axis with PID.
    auto p = [&](double s) { return ((m[j] * s + d[j] + kd) * s + kp) * s + ki; };
    const double scale = m[j] * std::pow(b.w2[j], 3);
    EXPECT_NEAR(p(-b.w1[j]), 0.0, 1e-12 * scale) << "pole at -w1, axis " << j;
    // Dividing by (s + w1) leaves s^2 + 2 xi2 w2 s + w2^2 (times m).
    const double c2 = (d[j] + kd) / m[j] - b.w1[j];
    const double c0 = ki / (m[j] * b.w1[j]);
    EXPECT_NEAR(c2, 2.0 * b.xi2[j] * b.w2[j], 1e-12) << "axis " << j;
    EXPECT_NEAR(c0, b.w2[j] * b.w2[j], 1e-12) << "axis " << j;
  }
}

TEST(BandwidthRule, EveryBaselineParameterHasAUnitDocAndDefaultWithinBounds) {
  for (const char* name : {"backstepping", "adsmc", "pid"}) {
    for (const ParamSpec& p : FindController(name).schema) {
      EXPECT_FALSE(p.unit.empty()) << name << "." << p.name;
      EXPECT_FALSE(p.doc.empty()) << name << "." << p.name;
      EXPECT_LE(p.min, p.default_value) << name << "." << p.name;
      EXPECT_GE(p.max, p.default_value) << name << "." << p.name;
      if (p.log_scale) {
        EXPECT_GT(p.min, 0.0) << name << "." << p.name;
      }
    }
  }
}

}  // namespace
}  // namespace vt
