#pragma once
/// Pseudo-differentiator G(s) = k s / (s + k) (the paper's k = 4), giving the
/// kinetic loop nu*_dot from nu* (text after eq. (27)). As a state-space
/// system: x_dot = k (u - x), y = k (u - x) (x is u low-passed at k rad/s).
/// Discretised exactly for an input linear between samples (first-order
/// hold, "ramp invariant"), not by forward Euler:
///   x(k+1) = E x(k) + (1 - E - g) u(k) + g u(k+1),  E = e^{-k h},  g = 1 - (1 - E) / (k h)
/// so a ramp gives exactly its slope once the transient e^{-k t} has passed
/// (a zero-order-hold discretisation would overstate it by k h / 2).
/// Kept causal with the state s = x - g u:
///   y(k) = k ((1 - g) u(k) - s(k)),   s(k+1) = E s(k) + (E g + 1 - E - g) u(k).
#include "../types.h"

namespace vt::tlc {

class PseudoDifferentiator {
 public:
  struct Params {
    double k{4.0};  ///< corner frequency (rad/s)
  };

  PseudoDifferentiator() = default;
  explicit PseudoDifferentiator(const Params& p) : p_(p) {}
  /// Starts at rest on u0: the output is 0 until u changes.
  void Reset(double h, const Vec3& u0);
  Vec3 Output(const Vec3& u) const { return p_.k * ((1.0 - g_) * u - s_); }
  void Advance(const Vec3& u) { s_ = decay_ * s_ + input_gain_ * u; }

 private:
  Params p_;
  double decay_{1.0};
  double g_{0.0};
  double input_gain_{0.0};
  Vec3 s_{Vec3::Zero()};
};

}  // namespace vt::tlc
