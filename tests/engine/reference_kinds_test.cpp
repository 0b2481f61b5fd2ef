#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/config_error.h"
#include "engine/reference.h"

namespace vt {
namespace {

ReferenceSpec Lemniscate() {
  ReferenceSpec r;
  r.kind = ReferenceSpec::Kind::kLemniscate;
  r.radius = 30.0;
  r.rate = 0.05;
  r.x0 = 1.0;
  r.y0 = -2.0;
  r.psi0 = 0.4;
  return r;
}

ReferenceSpec Waypoints() {
  ReferenceSpec r;
  r.kind = ReferenceSpec::Kind::kWaypoints;
  r.speed = 1.0;
  r.smoothing = 4.0;
  r.waypoints = {{30.0, 0.0}, {30.0, 20.0}, {-10.0, 20.0}, {-10.0, -5.0}};
  return r;
}

ReferenceSpec Survey() {
  ReferenceSpec r;
  r.kind = ReferenceSpec::Kind::kLawnmower;
  r.speed = 0.5;
  r.smoothing = 3.0;
  r.leg_length = 20.0;
  r.spacing = 4.0;
  r.legs = 3;
  r.psi0 = 0.3;
  return r;
}

ReferenceSpec Table() {
  ReferenceSpec r;
  r.kind = ReferenceSpec::Kind::kTable;
  // psi crosses pi: the table is unwrapped on load.
  r.table = {{0, 0, 0, 2.8}, {10, 3, 1, 3.1}, {20, 5, 4, -2.9}, {35, 6, 9, -2.5}, {50, 4, 12, -2.0}};
  return r;
}

/// Every new kind, with the times it has to be checked around (its joints).
struct Case {
  const char* name;
  ReferenceSpec spec;
  double t_end;
};
std::vector<Case> Cases() {
  return {{"lemniscate", Lemniscate(), 2.0 * std::numbers::pi / 0.05},
          {"waypoints", Waypoints(), 150.0},
          {"lawnmower", Survey(), 160.0},
          {"table", Table(), 49.0}};
}

TEST(ReferenceKinds, AnalyticDerivativesMatchFiniteDifferences) {
  for (const Case& c : Cases()) {
    const ReferenceGenerator g(c.spec);
    for (double t = 0.37; t < c.t_end; t += c.t_end / 211.0) {
      const double d = 1e-5;
      const ReferenceSample p = g.At(t + d), m = g.At(t - d), s = g.At(t);
      const Vec3 fd1 = (p.eta - m.eta) / (2 * d), fd2 = (p.eta_dot - m.eta_dot) / (2 * d);
      EXPECT_LT((fd1 - s.eta_dot).norm(), 1e-6 * (1.0 + s.eta_dot.norm())) << c.name << " t=" << t;
      EXPECT_LT((fd2 - s.eta_ddot).norm(), 1e-5 * (1.0 + s.eta_ddot.norm())) << c.name << " t=" << t;
    }
  }
}

TEST(ReferenceKinds, EtaAndTwoDerivativesAreContinuous) {
  for (const Case& c : Cases()) {
    const ReferenceGenerator g(c.spec);
    // A fine sweep: no sample-to-sample jump beyond what the next derivative allows.
    const double dt = 1e-3;
    ReferenceSample prev = g.At(0.0);
    double max_jump[3] = {0, 0, 0};
    for (double t = dt; t < c.t_end; t += dt) {
      const ReferenceSample s = g.At(t);
      max_jump[0] = std::max(max_jump[0], (s.eta - prev.eta).norm());
      max_jump[1] = std::max(max_jump[1], (s.eta_dot - prev.eta_dot).norm());
      max_jump[2] = std::max(max_jump[2], (s.eta_ddot - prev.eta_ddot).norm());
      prev = s;
    }
    EXPECT_LT(max_jump[0], 5e-3) << c.name;  // |eta_dot| <= ~1.5 m/s or rad/s
    EXPECT_LT(max_jump[1], 5e-4) << c.name;
    EXPECT_LT(max_jump[2], 5e-4) << c.name;
  }
}

TEST(ReferenceKinds, WaypointScheduleIsContinuousAcrossItsCornersAndStartsAtRest) {
  const ReferenceSpec r = Waypoints();
  const ReferenceGenerator g(r);
  const double corners[] = {30.0, 50.0, 90.0, 115.0};  // cumulative leg lengths / speed
  for (double tc : corners) {
    const ReferenceSample a = g.At(tc - 1e-9), b = g.At(tc + 1e-9);
    EXPECT_LT((a.eta - b.eta).norm(), 1e-8) << tc;
    EXPECT_LT((a.eta_dot - b.eta_dot).norm(), 1e-8) << tc;
    EXPECT_LT((a.eta_ddot - b.eta_ddot).norm(), 1e-8) << tc;
  }
  const ReferenceSample s0 = g.At(0.0);
  EXPECT_EQ(s0.eta_dot.norm(), 0.0);
  EXPECT_EQ(s0.eta(2), 0.0);  // the first leg's heading
  // Mid-leg, long after a corner, the path is on the leg at the set speed,
  // 3 tau behind the unsmoothed schedule.
  ReferenceSpec quick = r;
  quick.smoothing = 2.0;
  const ReferenceSample mid = ReferenceGenerator(quick).At(75.0);
  EXPECT_NEAR(mid.eta(0), 30.0 - (75.0 - 6.0 - 50.0), 1e-3);
  EXPECT_NEAR(mid.eta(1), 20.0, 1e-3);
  EXPECT_NEAR(mid.eta_dot.head<2>().norm(), 1.0, 1e-3);
  EXPECT_NEAR(mid.eta(2), std::numbers::pi, 1e-3);
  // It comes to rest on the last waypoint.
  const ReferenceSample end = g.At(400.0);
  EXPECT_NEAR(end.eta(0), -10.0, 1e-9);
  EXPECT_NEAR(end.eta(1), -5.0, 1e-9);
  EXPECT_LT(end.eta_dot.norm(), 1e-9);
}

TEST(ReferenceKinds, LawnmowerFollowsParallelLegs) {
  const ReferenceSpec r = Survey();
  const std::vector<Waypoint> w = LawnmowerWaypoints(r);
  ASSERT_EQ(w.size(), 5u);  // 3 legs and 2 crossings
  const double c = std::cos(0.3), s = std::sin(0.3);
  EXPECT_NEAR(w[0].x, 20.0 * c, 1e-12);
  EXPECT_NEAR(w[1].y, 20.0 * s + 4.0 * c, 1e-12);
  EXPECT_NEAR(w[4].x, 20.0 * c - 8.0 * s, 1e-12);
  // Late on the second leg (48 s to 88 s) the vessel heads back (psi0 + pi, the left turn).
  const ReferenceSample mid = ReferenceGenerator(r).At(86.0);
  EXPECT_NEAR(mid.eta(2), 0.3 + std::numbers::pi, 1e-3);
}

TEST(ReferenceKinds, LemniscateHeadingIsTheTangentAndNeverJumps) {
  for (double rate : {0.05, -0.05}) {
    ReferenceSpec r = Lemniscate();
    r.rate = rate;
    const ReferenceGenerator g(r);
    for (double t = 0.0; t < 400.0; t += 0.7) {
      const ReferenceSample s = g.At(t);
      const double tangent = std::atan2(s.eta_dot(1), s.eta_dot(0));
      EXPECT_NEAR(std::remainder(s.eta(2) - tangent, 2 * std::numbers::pi), 0.0, 1e-9) << t;
    }
    EXPECT_NEAR(g.At(0.0).eta(0), 1.0, 1e-12);
    EXPECT_NEAR(g.At(0.0).eta(1), -2.0, 1e-12);
  }
}

TEST(ReferenceKinds, TablePassesThroughItsRowsAndUnwrapsPsi) {
  const ReferenceSpec r = Table();
  const ReferenceGenerator g(r);
  EXPECT_NEAR(g.At(10.0).eta(0), 3.0, 1e-12);
  EXPECT_NEAR(g.At(20.0).eta(1), 4.0, 1e-12);
  EXPECT_NEAR(g.At(20.0).eta(2), -2.9 + 2 * std::numbers::pi, 1e-12);
  EXPECT_NEAR(g.At(60.0).eta(0), 4.0, 1e-12);  // held after the last row
  EXPECT_EQ(g.At(60.0).eta_dot.norm(), 0.0);
}

TEST(ReferenceKinds, ATableWhoseTimesDoNotIncreaseNamesTheRow) {
  ReferenceSpec r = Table();
  r.table[2].t = 5.0;
  try {
    ValidateReference(r, "scenario.reference");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "scenario.reference.table[2].t");
  }
}

}  // namespace
}  // namespace vt
