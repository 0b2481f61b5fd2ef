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
namespace vt::tlc {

/// |result| <= r always. Requires r > 0 and h0 > 0.
double Fhan(double x1, double x2, double r, double h0);

}  // namespace vt::tlc
