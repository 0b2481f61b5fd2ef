#pragma once
/// Han's time-optimal synthesis function fhan(x1, x2, r, h0) (J. Han, "From PID
/// to active disturbance rejection control", IEEE TIE 2009, eq. (17)), the
/// nonlinearity of the NTD of eq. (18). It returns the acceleration that brings
/// the discrete double integrator (x1, x2) to the origin in minimum time with
/// |acceleration| <= r; h0 is the filter factor (the paper's h1):
///   d = r h0^2, a0 = h0 x2, y = x1 + a0, a1 = sqrt(d (d + 8 |y|)),
///   a2 = a0 + sgn(y) (a1 - d) / 2, a = (a0 + y) fsg(y, d) + a2 (1 - fsg(y, d)),
///   fhan = -r (a / d) fsg(a, d) - r sgn(a) (1 - fsg(a, d)),
///   fsg(x, d) = (sgn(x + d) - sgn(x - d)) / 2.
/// Inside its linear zone (|y| <= d, |a| <= d) fhan = -(x1 + 2 h0 x2) / h0^2.
#include <cmath>

namespace vt::tlc {

/// |result| <= r always. Requires r > 0 and h0 > 0.
double Fhan(double x1, double x2, double r, double h0);

/// fhan with r and h0 fixed, for the NTD's sub-step loop: the same value as
/// Fhan(x1, x2, r, h0) bit for bit (tests/tlc/ntd_substep_test.cpp), but d is
/// computed once and each zone computes only its own branch of the formula,
/// leaving out the terms it multiplies by an exact 0 or 1:
///   |y| < d:  a = a0 + y (no square root);   |y| > d:  a = a2;
///   |a| > d:  fhan = -r sgn(a) (no division); |a| < d:  fhan = -r a / d.
/// Adding an exact 0 changes nothing but the sign of a zero, so where the
/// kept term is a zero whose sign that could change (and at the zone edges,
/// and where a term would overflow: the formula's inf * 0 is NaN) it returns
/// Fhan itself.
class FhanKernel {
 public:
  FhanKernel() = default;
  FhanKernel(double r, double h0)
      : r_(r), h0_(h0), d_(r * h0 * h0), no_overflow_(d_ * 1e300), a2_finite_(d_ < 1e150) {}

  double operator()(double x1, double x2) const {
    const double a0 = h0_ * x2;
    const double y = x1 + a0;
    const double abs_y = std::abs(y);
    double a = a0 + y;
    if (abs_y < d_ && (a != 0.0 || (!std::signbit(a) && a2_finite_))) {
      // fsg(y, d) = 1: a = (a0 + y) 1 + a2 0. For a = +0 too (an axis at rest):
      // +0 plus the zero a2 0 is +0 whatever a2's sign, if a2 is finite
      // (|y| < d bounds it unless d d overflows).
    } else if (abs_y > d_ && std::isfinite(a)) {
      // fsg(y, d) = 0: a = (a0 + y) 0 + a2 1. sgn(y) = +-1 here, so the
      // product is a negation: the same value without the sign's conversion.
      const double root = std::sqrt(d_ * (d_ + 8.0 * abs_y)) - d_;
      a = a0 + (y > 0.0 ? root : -root) / 2.0;
      // a = +0 (a ramp tracked in steady state lands on it): (a0 + y) 0 + (+0)
      // is +0 whatever the sign of the first zero, so the linear case below.
      if (a == 0.0 && std::signbit(a)) return Fhan(x1, x2, r_, h0_);
    } else {
      return Fhan(x1, x2, r_, h0_);
    }
    const double abs_a = std::abs(a);
    // fsg(a, d) = 0: -r (a / d) 0 - r sgn(a) 1; a / d finite; sgn(a) = +-1.
    if (abs_a > d_ && abs_a < no_overflow_) return a > 0.0 ? -r_ : r_;
    if (abs_a < d_) {
      // fsg(a, d) = 1: -r (a / d) 1 - r sgn(a) 0; the zero subtracted leaves
      // any nonzero value as it is, and -r (+0 / d) = -0 as Fhan gives it.
      const double linear = -r_ * (a / d_);
      if (linear != 0.0 || a == 0.0) return linear;
    }
    return Fhan(x1, x2, r_, h0_);
  }

  static double Sgn(double x) { return (x > 0.0) - (x < 0.0); }
  static double Fsg(double x, double d) { return 0.5 * (Sgn(x + d) - Sgn(x - d)); }

 private:
  double r_{1.0}, h0_{1.0}, d_{1.0}, no_overflow_{1e300};
  bool a2_finite_{true};
};

}  // namespace vt::tlc
