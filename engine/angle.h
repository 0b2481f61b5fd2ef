#pragma once
#include <cmath>
#include <numbers>

namespace vt {

/// Wraps an angle to (-pi, pi], the convention for every heading error.
inline double WrapToPi(double a) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  // Tracking errors are almost always already in range; remainder() is slow.
  if (a > -std::numbers::pi && a <= std::numbers::pi) return a;
  double w = std::remainder(a, kTwoPi);  // in [-pi, pi]
  if (w <= -std::numbers::pi) w += kTwoPi;
  return w;
}

}  // namespace vt
