#include "simulator.h"

#include <chrono>
#include <cmath>

#include "config_error.h"
#include "heading_rotation.h"
#include "rk4.h"
#include "step_recorder.h"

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

namespace {

const Vec3& AtStage(const StageDisturbance& b, Rk4Stage stage) {
  switch (stage) {
    case Rk4Stage::kStart: return b.start;
    case Rk4Stage::kMid1:
    case Rk4Stage::kMid2: return b.mid;
    case Rk4Stage::kEnd: break;
  }
  return b.end;
}

/// The recorded quantities of step k (b_start: the disturbance at t_k).
StepSample Sample(const Plant& plant, const Mat3& m_inv, bool has_current, const ControllerInput& in,
                  const ControllerTelemetry& tel, const Vec3& tau_o, const Vec3& tau, const Vec3& b_start) {
  StepSample s;
  s.t = in.t;
  s.eta = in.eta;
  s.eta_d = in.ref.eta;
  s.eta_d_filtered = tel.eta_d_filtered;
  s.nu = in.nu;
  s.nu_command = tel.nu_command;
  s.tau_o = tau_o;
  s.tau = tau;
  // The true lumped disturbance the controller faces: M^-1 b, plus the current's effect when there is one.
  if (has_current) {
    s.disturbance = m_inv * b_start + CurrentAcceleration(plant, in.eta(2), in.nu);
  } else {
    s.disturbance = m_inv * b_start;
  }
  s.disturbance_estimate = tel.disturbance_estimate;
  s.unmodeled = UnmodeledDynamics(plant, in.nu);
  s.unmodeled_estimate = tel.unmodeled_estimate;
  s.zeta = tel.zeta;
  s.phi_hat = tel.phi_hat;
  s.omega_hat = tel.omega_hat;
  return s;
}

}  // namespace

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
  StepRecorder recorder(result.record, options.record, n_steps, options.record_every, options.sink);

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

    if (recorder.Due(k)) recorder.Put(Sample(plant, m_inv, has_current, in, tel, tau_o, tau, b.start));

    controller.Advance(in, tau);
    if (k == n_steps) break;
    acc.AddInput(tau, saturated, h);

    // The plant's inputs at each stage: tau held, b sampled at the stage's time.
    // One sincos of psi for the four stages: each stage's heading is psi plus a
    // small angle (h/2 r or h r), rotated to (heading_rotation.h).
    const double psi = x(2);
    const CosSin at_psi{std::cos(psi), std::sin(psi)};
    x = Rk4StepByStage(
        [&](Rk4Stage stage, double, const PlantState& xs) {
          const Vec3& bs = AtStage(b, stage);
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
  recorder.Finish();
  result.final_state = x;
  result.metrics = acc.metrics();
  result.metrics.wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace vt
