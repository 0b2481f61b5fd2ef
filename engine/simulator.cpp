#include "simulator.h"

#include <chrono>
#include <cmath>

#include "config_error.h"
#include "heading_rotation.h"
#include "record_stager.h"
#include "rk4.h"

namespace vt {

Vec3 Saturate(const Vec3& tau_o, const Vec3& tau_min, const Vec3& tau_max, std::array<bool, 3>* saturated) {
  Vec3 tau;
  for (int i = 0; i < 3; ++i) {
    const bool high = tau_o(i) > tau_max(i), low = tau_o(i) < tau_min(i);
    tau(i) = high ? tau_max(i) : (low ? tau_min(i) : tau_o(i));
    if (saturated != nullptr) (*saturated)[i] = high || low;
  }
  return tau;
}

void ValidateSimOptions(const SimOptions& options) {
  if (options.record_every < 1 || options.record_every > 1'000'000) {
    throw ConfigError("record_every", "must be an integer in [1, 1000000], got " + std::to_string(options.record_every));
  }
  RequireFiniteInRange("divergence_bound", options.divergence_bound, 1e-3, 1e12);
}

SimResult Simulate(const Scenario& scenario, Controller& controller, const SimOptions& options) {
  ValidateScenario(scenario);
  ValidateSimOptions(options);
  const auto wall_start = std::chrono::steady_clock::now();

  const long n_steps = StepCount(scenario);
  const double h = scenario.h;
  const Plant plant{scenario.vessel, scenario.theta, scenario.disturbance};
  const Mat3 m_inv = MassMatrix(scenario.vessel).inverse();
  const bool has_current = scenario.disturbance.current.speed != 0.0;
  const bool paper_plant = HasPaperPlant(plant);

  SimResult result;
  const size_t every = static_cast<size_t>(options.record_every);
  if (options.record) result.record.Allocate(static_cast<size_t>(n_steps) / every + 1);
  double* const record_base = result.record.Mutable(kT).data();
  const size_t record_stride = result.record.stride();

  PlantState x;
  x << scenario.eta0, scenario.nu0;
  ControllerContext ctx;
  ctx.model = ControllerModel(scenario);
  ctx.tau_max = scenario.tau_max;
  ctx.tau_min = scenario.tau_min;
  ctx.h = h;
  ctx.t0 = 0.0;
  ctx.eta0 = scenario.eta0;
  ctx.nu0 = scenario.nu0;
  ctx.ref0 = EvalReference(scenario.reference, 0.0);
  controller.Reset(ctx);

  const ReferenceGenerator reference(scenario.reference);
  DisturbanceGenerator disturbance(scenario.disturbance, h, scenario.T);
  MetricsAccumulator acc(scenario.settle_time);
  size_t recorded = 0;
  RecordStager w(record_base, record_stride);

  for (long k = 0; k <= n_steps; ++k) {
    if (options.stop != nullptr && k % kStopCheckSteps == 0 && options.stop->load(std::memory_order_relaxed)) {
      result.stopped = true;
      break;
    }
    const double t = static_cast<double>(k) * h;
    ControllerInput in;
    in.t = t;
    in.eta = x.head<3>();
    in.nu = x.tail<3>();
    in.ref = reference.At(t);
    const StageDisturbance b = disturbance.StagesAtStep(k);

    const Vec3 tau_o = controller.Output(in);
    std::array<bool, 3> saturated{};
    const Vec3 tau = Saturate(tau_o, scenario.tau_min, scenario.tau_max, &saturated);

    const ControllerTelemetry& tel = controller.Telemetry();
    acc.AddSample(t, TrackingError(in.ref.eta, in.eta), TrackingError(tel.eta_d_filtered, in.eta));

    if (options.record && static_cast<size_t>(k) % every == 0) {
      w.Put(kT, t);
      w.Put(kX, in.eta);
      w.Put(kXd, in.ref.eta);
      w.Put(kXf, tel.eta_d_filtered);
      w.Put(kU, in.nu);
      w.Put(kUc, tel.nu_command);
      w.Put(kTauO1, tau_o);
      w.Put(kTau1, tau);
      // The true lumped disturbance the controller faces: M^-1 b, plus the current's effect when there is one.
      if (has_current) {
        w.Put(kD1, m_inv * b.start + CurrentAcceleration(plant, in.eta(2), in.nu));
      } else {
        w.Put(kD1, m_inv * b.start);
      }
      w.Put(kDhat1, tel.disturbance_estimate);
      w.Put(kXi1, UnmodeledDynamics(plant, in.nu));
      w.Put(kXihat1, tel.unmodeled_estimate);
      w.Put(kZeta1, tel.zeta);
      w.Put(kPhiHat, tel.phi_hat);
      w.Put(kOmegaHat1, tel.omega_hat);
      w.EndSample();
      ++recorded;
    }

    controller.Advance(in, tau);
    if (k == n_steps) break;
    acc.AddInput(tau, saturated, h);

    // Rk4Step asks for the stage times t, t + h/2, t + h computed exactly as here.
    // One sincos of psi for the four stages: each stage's heading is psi plus a
    // small angle (h/2 r or h r), rotated to (heading_rotation.h).
    const double t_mid = t + 0.5 * h;
    const double psi = x(2);
    const CosSin at_psi{std::cos(psi), std::sin(psi)};
    x = Rk4Step(
        [&](double ts, const PlantState& xs) {
          const Vec3& bs = ts == t ? b.start : (ts == t_mid ? b.mid : b.end);
          const CosSin cs = RotateHeading(at_psi, psi, xs(2));
          return paper_plant ? PaperPlantDerivatives(plant, xs, cs.c, cs.s, tau, bs)
                             : CalcDerivatives(plant, xs, cs.c, cs.s, tau, bs);
        },
        t, x, h);

    const double position_error = (x.head<2>() - in.ref.eta.head<2>()).norm();
    if (!x.allFinite() || position_error > options.divergence_bound ||
        x.tail<3>().norm() > options.divergence_bound) {
      acc.metrics().diverged = true;
      acc.metrics().diverged_at = t + h;
      break;
    }
  }

  acc.Finish();
  if (options.record) {
    w.Finish();
    result.record.Truncate(recorded);
  }
  result.final_state = x;
  result.metrics = acc.metrics();
  result.metrics.wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace vt
