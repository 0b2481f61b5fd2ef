#include "metrics.h"

#include <algorithm>
#include <cmath>

#include "angle.h"

namespace vt {

Vec3 TrackingError(const Vec3& eta_d, const Vec3& eta) {
  return Vec3(eta_d(0) - eta(0), eta_d(1) - eta(1), WrapToPi(eta_d(2) - eta(2)));
}

MetricsAccumulator::MetricsAccumulator(double settle_time) { m_.settle_time = settle_time; }

void MetricsAccumulator::AddSample(double t, const Vec3& e, const Vec3& e_filtered) {
  for (int i = 0; i < 3; ++i) {
    if (t >= m_.settle_time) m_.max_error_after_settle[i] = std::max(m_.max_error_after_settle[i], std::abs(e(i)));
  }
  if (have_prev_) {
    const double dt = t - t_prev_;
    for (int i = 0; i < 3; ++i) {
      const double a0 = std::abs(e_prev_(i)), a1 = std::abs(e(i));
      m_.itae[i] += 0.5 * dt * (t_prev_ * a0 + t * a1);
      m_.iae[i] += 0.5 * dt * (a0 + a1);
      m_.ise[i] += 0.5 * dt * (e_prev_(i) * e_prev_(i) + e(i) * e(i));
      m_.itae_vs_filtered[i] += 0.5 * dt * (t_prev_ * std::abs(ef_prev_(i)) + t * std::abs(e_filtered(i)));
    }
  }
  have_prev_ = true;
  t_prev_ = t;
  e_prev_ = e;
  ef_prev_ = e_filtered;
}

void MetricsAccumulator::AddInput(const Vec3& tau, const std::array<bool, 3>& saturated, double h) {
  for (int i = 0; i < 3; ++i) {
    m_.control_energy[i] += std::abs(tau(i)) * h;
    if (have_tau_prev_) m_.total_variation[i] += std::abs(tau(i) - tau_prev_(i));
    if (saturated[i]) m_.saturated_fraction[i] += 1.0;
  }
  have_tau_prev_ = true;
  tau_prev_ = tau;
  ++input_steps_;
}

void MetricsAccumulator::Finish() {
  if (input_steps_ > 0) {
    for (double& f : m_.saturated_fraction) f /= static_cast<double>(input_steps_);
  }
  m_.steps = input_steps_;
}

}  // namespace vt
