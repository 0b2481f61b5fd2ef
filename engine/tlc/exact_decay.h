#pragma once
/// Exact discretisation of the first-order system x_dot = -a x + u for an
/// input u held over one step h (zero-order hold):
///   x(k+1) = e^{-a h} x(k) + (1 - e^{-a h}) / a * u(k)      (h u(k) when a = 0)
/// Used by the adaptive laws (39), (41) and the ESO (36): unlike forward Euler it
/// cannot overshoot or go unstable for any a h, and a non-negative state with a
/// non-negative input stays non-negative (Phi_hat, omega_hat).
#include <cmath>

namespace vt::tlc {

class ExactDecay {
 public:
  /// a >= 0 (1/s), h > 0 (s). Computes the two coefficients once.
  void Configure(double a, double h) {
    decay_ = std::exp(-a * h);
    gain_ = a * h > 1e-12 ? (1.0 - decay_) / a : h;
  }
  template <typename T>
  T Step(const T& x, const T& u) const {
    return decay_ * x + gain_ * u;
  }
  double decay() const { return decay_; }
  double gain() const { return gain_; }

 private:
  double decay_{1.0};
  double gain_{0.0};
};

}  // namespace vt::tlc
