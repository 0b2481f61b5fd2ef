#include <gtest/gtest.h>

#include <cstring>

#include "engine/config_error.h"
#include "engine/controller_registry.h"
#include "engine/simulator.h"

namespace vt {
namespace {

SimResult RunNamed(const Scenario& s, const std::string& controller, std::map<std::string, double> params = {}) {
  ControllerConfig c{controller, std::move(params), {}};
  auto ctl = MakeController(c);
  return Simulate(s, *ctl);
}

TEST(OpenLoop, ConstantSurgeForceReachesSteadySpeed) {
  Scenario s = FindScenario("calm");
  s.eta0.setZero();
  s.T = 600.0;
  const SimResult r = RunNamed(s, "open_loop", {{"tau_u", 1.0}});
  const VesselParams v;
  EXPECT_NEAR(r.final_state(3), 1.0 / v.d11, 1e-6);
  EXPECT_EQ(r.final_state(4), 0.0);
  EXPECT_EQ(r.final_state(5), 0.0);
}

TEST(OpenLoop, TableIsInterpolatedLinearly) {
  Scenario s = FindScenario("calm");
  s.T = 2.0;
  ControllerConfig c{"open_loop", {}, {{0.0, Vec3(0, 0, 0)}, {1.0, Vec3(2, 0, -1)}}};
  auto ctl = MakeController(c);
  const SimResult r = Simulate(s, *ctl);
  EXPECT_NEAR(r.record[kTau1][50], 1.0, 1e-12);   // t = 0.5
  EXPECT_NEAR(r.record[kTau3][50], -0.5, 1e-12);
  EXPECT_NEAR(r.record[kTau1][150], 2.0, 1e-12);  // held after the end
}

TEST(Simulator, TwoIdenticalRunsAreBitIdentical) {
  const Scenario s = FindScenario("paper-case2");
  const SimResult a = RunNamed(s, "pid"), b = RunNamed(s, "pid");
  ASSERT_EQ(a.record.samples, b.record.samples);
  for (int c = 0; c < kChannelCount; ++c) {
    ASSERT_EQ(0, std::memcmp(a.record[static_cast<Channel>(c)].data(), b.record[static_cast<Channel>(c)].data(),
                             a.record.samples * sizeof(double)))
        << ChannelNames()[c];
  }
  EXPECT_EQ(0, std::memcmp(a.metrics.itae.data(), b.metrics.itae.data(), sizeof(Axis3)));
}

TEST(Simulator, RecordsEveryKthSampleButMetricsUseAll) {
  const Scenario s = FindScenario("paper-case1");
  ControllerConfig c{"pid", {}, {}};
  auto a = MakeController(c);
  auto b = MakeController(c);
  SimOptions every10;
  every10.record_every = 10;
  const SimResult full = Simulate(s, *a), decimated = Simulate(s, *b, every10);
  EXPECT_EQ(full.record.samples, 30001u);
  EXPECT_EQ(decimated.record.samples, 3001u);
  EXPECT_EQ(decimated.record[kX][300], full.record[kX][3000]);
  EXPECT_EQ(full.metrics.itae, decimated.metrics.itae);
}

TEST(Simulator, AppliedTauNeverExceedsLimits) {
  const SimResult r = RunNamed(FindScenario("paper-case2"), "pid");
  for (size_t i = 0; i < r.record.samples; ++i) {
    for (int a = 0; a < 3; ++a) ASSERT_LE(std::abs(r.record[static_cast<Channel>(kTau1 + a)][i]), 10.0);
  }
}

TEST(Simulator, PidTracksThePaperCircleInCalm) {
  const SimResult r = RunNamed(FindScenario("calm"), "pid");
  EXPECT_FALSE(r.metrics.diverged);
  EXPECT_LT(r.metrics.max_error_after_settle[0], 0.05);
  EXPECT_LT(r.metrics.max_error_after_settle[1], 0.05);
  EXPECT_LT(r.metrics.max_error_after_settle[2], 0.05);
}

TEST(Metrics, ConstantErrorGivesClosedFormIntegrals) {
  MetricsAccumulator acc(0.0);
  const double c = 0.3, h = 0.01, T = 300.0;
  for (long k = 0; k <= 30000; ++k) acc.AddSample(k * h, Vec3(c, -c, 2 * c), Vec3(c, c, c));
  const Metrics& m = acc.metrics();
  EXPECT_NEAR(m.itae[0], c * T * T / 2, 1e-6);
  EXPECT_NEAR(m.itae[2], 2 * c * T * T / 2, 1e-6);
  EXPECT_NEAR(m.iae[1], c * T, 1e-9);
  EXPECT_NEAR(m.ise[1], c * c * T, 1e-9);
  EXPECT_NEAR(m.max_error_after_settle[2], 2 * c, 0.0);
}

TEST(Metrics, RampErrorItaeIsTCubedOverThree) {
  // e(t) = t: ITAE = T^3 / 3; the trapezoid rule errs by h^2 T / 6 * d2(t^2)/dt2 / 2.
  MetricsAccumulator acc(0.0);
  const double h = 0.01, T = 10.0;
  for (long k = 0; k <= 1000; ++k) acc.AddSample(k * h, Vec3(k * h, 0, 0), Vec3::Zero());
  EXPECT_NEAR(acc.metrics().itae[0], T * T * T / 3, h * h * T / 3 + 1e-9);
}

TEST(Metrics, InputIntegralsAndSaturatedFraction) {
  MetricsAccumulator acc(0.0);
  acc.AddInput(Vec3(1, -2, 0), {true, false, false}, 0.5);
  acc.AddInput(Vec3(-1, -2, 0), {false, false, false}, 0.5);
  acc.Finish();
  const Metrics& m = acc.metrics();
  EXPECT_DOUBLE_EQ(m.control_energy[0], 1.0);
  EXPECT_DOUBLE_EQ(m.control_energy[1], 2.0);
  EXPECT_DOUBLE_EQ(m.total_variation[0], 2.0);
  EXPECT_DOUBLE_EQ(m.saturated_fraction[0], 0.5);
  EXPECT_EQ(m.steps, 2);
}

TEST(Metrics, HeadingErrorIsWrapped) {
  const Vec3 e = TrackingError(Vec3(0, 0, 3.1), Vec3(0, 0, -3.1));
  EXPECT_NEAR(e(2), 6.2 - 2 * M_PI, 1e-12);
}

std::string FieldOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.field();
  }
  return "<no error>";
}

TEST(BadInput, EveryCaseNamesTheField) {
  auto sim = [](Scenario s) {
    return [s] {
      ControllerConfig c{"pid", {}, {}};
      auto ctl = MakeController(c);
      Simulate(s, *ctl);
    };
  };
  Scenario s = FindScenario("calm");
  Scenario neg_h = s; neg_h.h = -0.01;
  Scenario zero_h = s; zero_h.h = 0.0;
  Scenario nan_h = s; nan_h.h = std::nan("");
  Scenario nan_t = s; nan_t.T = std::nan("");
  Scenario huge_t = s; huge_t.T = 1e6;  // 1e8 steps
  Scenario bad_mass = s; bad_mass.vessel.m22 = -1.0;
  Scenario bad_limit = s; bad_limit.tau_max(1) = std::nan("");
  EXPECT_EQ(FieldOf(sim(neg_h)), "h");
  EXPECT_EQ(FieldOf(sim(zero_h)), "h");
  EXPECT_EQ(FieldOf(sim(nan_h)), "h");
  EXPECT_EQ(FieldOf(sim(nan_t)), "T");
  EXPECT_EQ(FieldOf(sim(huge_t)), "T");
  EXPECT_EQ(FieldOf(sim(bad_mass)), "vessel.m22");
  EXPECT_EQ(FieldOf(sim(bad_limit)), "tau_max[1]");
  EXPECT_EQ(FieldOf([] { FindScenario("nope"); }), "scenario");
  EXPECT_EQ(FieldOf([] { MakeController({"nope", {}, {}}); }), "controller");
  EXPECT_EQ(FieldOf([] { MakeController({"pid", {{"kp_9", 1.0}}, {}}); }), "params.kp_9");
  EXPECT_EQ(FieldOf([] { MakeController({"pid", {{"kp_1", std::nan("")}}, {}}); }), "params.kp_1");
  EXPECT_EQ(FieldOf([] { MakeController({"pid", {{"kp_1", -5.0}}, {}}); }), "params.kp_1");
  EXPECT_EQ(FieldOf([] { MakeController({"open_loop", {}, {{1.0, Vec3::Zero()}, {0.5, Vec3::Zero()}}}); }),
            "tau_table[1].t");
}

}  // namespace
}  // namespace vt
