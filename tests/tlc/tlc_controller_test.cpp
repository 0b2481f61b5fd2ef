// The composition of tlc_controller.cpp: the order within a sample and what
// each block receives, as docs/model.md describes.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/controller_registry.h"
#include "engine/scenario.h"
#include "engine/tlc/tlc_controller.h"

namespace vt {
namespace {

constexpr double kH = 0.01;

struct Rig {
  explicit Rig(std::map<std::string, double> params = {})
      : ctl(ParamValues::Resolve(TlcController::Schema(), params)) {
    const Scenario s = FindScenario("paper-case2");
    ctx.model = s.vessel;
    ctx.tau_max = s.tau_max;
    ctx.tau_min = s.tau_min;
    ctx.h = kH;
    ctx.eta0 = s.eta0;
    ctx.nu0 = s.nu0;
    ctx.ref0 = EvalReference(s.reference, 0.0);
    ctl.Reset(ctx);
    in.t = 0.0;
    in.eta = s.eta0;
    in.nu = Vec3(0.1, -0.05, 0.02);
    in.ref = ctx.ref0;
  }
  TlcController ctl;
  ControllerContext ctx;
  ControllerInput in;
};

TEST(TlcController, OutputOnlyReadsTheStatesAtK) {
  Rig rig;
  const Vec3 first = rig.ctl.Output(rig.in);
  EXPECT_EQ(rig.ctl.Output(rig.in), first);  // no state moved
  rig.ctl.Advance(rig.in, first);
  EXPECT_NE(rig.ctl.Output(rig.in), first);  // Advance did
}

TEST(TlcController, TheEsoIsDrivenByTheAppliedTauNotTheCommand) {
  // Two identical controllers; one is told the command was applied, the other
  // that it was clipped by 2 N in surge. Its phi is 2 / m11 smaller, so its
  // d_hat(k+1) is larger by exactly (1 - e^{-beta1 h}) 2 / m11 (eq. (36)).
  Rig a({{"nn", 0}}), b({{"nn", 0}});
  const Vec3 tau_o = a.ctl.Output(a.in);
  b.ctl.Output(b.in);
  a.ctl.Advance(a.in, tau_o);
  b.ctl.Advance(b.in, tau_o - Vec3(2.0, 0, 0));
  a.ctl.Output(a.in);
  b.ctl.Output(b.in);
  const double beta1 = 5.0, m11 = VesselParams{}.m11;
  const Vec3 diff = b.ctl.internals().d_hat - a.ctl.internals().d_hat;
  EXPECT_NEAR(diff(0), (1.0 - std::exp(-beta1 * kH)) * 2.0 / m11, 1e-12);
  EXPECT_NEAR(diff(1), 0.0, 1e-15);
}

TEST(TlcController, CommandIsEquation43) {
  Rig rig;
  for (int k = 0; k < 50; ++k) {  // let every adaptive state move a little
    const Vec3 tau_o = rig.ctl.Output(rig.in);
    rig.ctl.Advance(rig.in, tau_o.cwiseMin(rig.ctx.tau_max).cwiseMax(rig.ctx.tau_min));
  }
  const Vec3 tau_o = rig.ctl.Output(rig.in);
  const TlcController::Internals& i = rig.ctl.internals();
  const Vec3 m(VesselParams{}.m11, VesselParams{}.m22, VesselParams{}.m33);
  const Vec3 expected =
      rig.ctl.kinetic_loop().telemetry().tau_k + i.u_s - m.cwiseProduct(i.v_n) - m.cwiseProduct(i.d_hat) -
      m.cwiseProduct(i.v_r);
  EXPECT_LT((tau_o - expected).norm(), 1e-12);
  EXPECT_GT(i.u_s.norm(), 0.0);   // zeta moved under the clipped start
  EXPECT_GT(i.d_hat.norm(), 0.0);
  EXPECT_GT(i.v_r.norm(), 0.0);
  EXPECT_GT(i.v_n.norm(), 0.0);
}

TEST(TlcController, SwitchedOffBlocksContributeNothing) {
  Rig rig({{"eso", 0}, {"nn", 0}, {"robust", 0}, {"aux", 0}});
  for (int k = 0; k < 50; ++k) {
    const Vec3 tau_o = rig.ctl.Output(rig.in);
    rig.ctl.Advance(rig.in, tau_o.cwiseMin(rig.ctx.tau_max).cwiseMax(rig.ctx.tau_min));
  }
  const Vec3 tau_o = rig.ctl.Output(rig.in);
  EXPECT_EQ(tau_o, rig.ctl.kinetic_loop().telemetry().tau_k);
  EXPECT_EQ(rig.ctl.Telemetry().disturbance_estimate, Vec3::Zero());
  EXPECT_EQ(rig.ctl.Telemetry().unmodeled_estimate, Vec3::Zero());
  EXPECT_EQ(rig.ctl.Telemetry().zeta, Vec3::Zero());
  EXPECT_EQ(rig.ctl.Telemetry().phi_hat, 0.0);
  EXPECT_EQ(rig.ctl.Telemetry().omega_hat, Vec3::Zero());
}

}  // namespace
}  // namespace vt
