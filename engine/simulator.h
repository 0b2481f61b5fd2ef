#pragma once
/// Runs one scenario with one controller (fixed-step RK4, zero-order hold, docs/model.md). Per sample k, with
/// t_k = k h:
///   1. reference eta_d(t_k) and the measurement (eta_k, nu_k)
///   2. tau_o = controller.Output(...)         (states at k)
///   3. tau = sat(tau_o), eq. (14)             (the actuator model)
///   4. record and accumulate metrics
///   5. controller.Advance(..., tau)           (states to k+1)
///   6. one RK4 step of the plant over [t_k, t_k + h] with tau held and
///      b(t) evaluated at the stage times
/// Deterministic and allocation-free inside the loop (the record, or its chunk, is sized first).
#include <atomic>

#include "controller.h"
#include "metrics.h"
#include "plant.h"
#include "record.h"
#include "record_sink.h"
#include "scenario.h"

namespace vt {

struct SimOptions {
  int record_every{1};          ///< keep every k-th sample in the record (metrics use all)
  bool record{true};            ///< false: metrics only (the tuner's evaluations)
  double divergence_bound{1e4}; ///< |position error| (m) or |nu| beyond which the run is stopped
  /// Polled every kStopCheckSteps steps: once true the run ends early with
  /// SimResult::stopped set (a cancelled job must not wait for a long run).
  const std::atomic<bool>* stop{nullptr};
  /// Non-null (with record): the record goes to the sink a chunk at a time and
  /// SimResult::record stays empty, so the run holds one chunk, not its length.
  RecordSink* sink{nullptr};
};

/// Steps between two polls of SimOptions::stop: a relaxed atomic load per
/// 1024 steps is free next to the steps, and 1024 steps take well under 10 ms.
inline constexpr long kStopCheckSteps = 1024;

struct SimResult {
  Record record;
  Metrics metrics;
  PlantState final_state{PlantState::Zero()};
  bool stopped{false};  ///< SimOptions::stop ended the run early: its metrics and record are partial
};

/// Throws ConfigError for an invalid scenario or options.
void ValidateSimOptions(const SimOptions& options);

SimResult Simulate(const Scenario& scenario, Controller& controller, const SimOptions& options = {});

/// Saturation of eq. (14): element-wise clamp; sets saturated[i] when clipped.
Vec3 Saturate(const Vec3& tau_o, const Vec3& tau_min, const Vec3& tau_max, std::array<bool, 3>* saturated);

}  // namespace vt
