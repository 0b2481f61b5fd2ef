#pragma once
/// Run metrics, accumulated sample by sample at the full rate (independent of
/// the record's decimation). Errors are e = eta_d - eta with psi wrapped to
/// (-pi, pi]. Integrals of errors use the trapezoid rule over the samples
/// (ITAE of eq. (65)); integrals of tau are exact for the zero-order hold.
#include <limits>

#include "types.h"

namespace vt {

struct Metrics {
  Axis3 itae{};               ///< int t |eta_d - eta| dt, eq. (65)
  Axis3 itae_vs_filtered{};   ///< the same against eta_d* (the loop's own error)
  Axis3 iae{};                ///< int |e| dt
  Axis3 ise{};                ///< int e^2 dt
  Axis3 max_error_after_settle{};  ///< max |e| over t >= settle_time
  Axis3 control_energy{};     ///< int |tau| dt (applied tau)
  Axis3 total_variation{};    ///< sum |tau_k - tau_{k-1}| (chattering)
  Axis3 saturated_fraction{}; ///< fraction of steps with tau_o beyond a limit
  double settle_time{0.0};
  long steps{0};
  double wall_ms{0.0};
  bool diverged{false};
  double diverged_at{std::numeric_limits<double>::quiet_NaN()};
};

class MetricsAccumulator {
 public:
  explicit MetricsAccumulator(double settle_time);
  /// One sample at time t: e and e_filtered already wrapped; tau the applied input
  /// held until the next sample; saturated[i] when tau_o(i) was clipped.
  void AddSample(double t, const Vec3& e, const Vec3& e_filtered);
  void AddInput(const Vec3& tau, const std::array<bool, 3>& saturated, double h);
  const Metrics& metrics() const { return m_; }
  Metrics& metrics() { return m_; }
  /// Turns the saturated-step counts into fractions; call once at the end.
  void Finish();

 private:
  Metrics m_;
  bool have_prev_{false};
  double t_prev_{0.0};
  Vec3 e_prev_{Vec3::Zero()};
  Vec3 ef_prev_{Vec3::Zero()};
  bool have_tau_prev_{false};
  Vec3 tau_prev_{Vec3::Zero()};
  long input_steps_{0};
};

/// psi component wrapped to (-pi, pi].
Vec3 TrackingError(const Vec3& eta_d, const Vec3& eta);

}  // namespace vt
