#pragma once
/// cos and sin of a heading psi + d from those of psi, for the small d of an
/// RK4 stage (d = h/2 r or h r): the angle-addition formulas with cos d and
/// sin d from their Taylor series, which for |d| <= kSmallAngle are exact to
/// below double rounding (the first term left out, d^9/9!, is < 3e-24). The
/// plant's stages 2-4 take their J(psi) from stage 1's sincos this way instead
/// of three more sincos calls; larger d (a run diverging) calls sincos.
#include <cmath>

namespace vt {

struct CosSin {
  double c, s;
};

inline constexpr double kSmallAngle = 0.01;

/// cos and sin of `to` from those of `from` (at), close headings.
inline CosSin RotateHeading(CosSin at, double from, double to) {
  const double d = to - from;  // exact when within a factor 2 of each other (Sterbenz), else within an ulp of to
  if (d == 0.0) return at;
  if (!(std::abs(d) <= kSmallAngle)) return {std::cos(to), std::sin(to)};
  const double d2 = d * d;
  const double sin_d = d * (1.0 - d2 * (1.0 / 6) * (1.0 - d2 * (1.0 / 20) * (1.0 - d2 * (1.0 / 42))));
  const double cos_d = 1.0 - d2 * 0.5 * (1.0 - d2 * (1.0 / 12) * (1.0 - d2 * (1.0 / 30) * (1.0 - d2 * (1.0 / 56))));
  return {at.c * cos_d - at.s * sin_d, at.s * cos_d + at.c * sin_d};
}

}  // namespace vt
