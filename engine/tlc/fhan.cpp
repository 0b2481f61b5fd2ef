#include "fhan.h"

#include <cmath>

namespace vt::tlc {

double Fhan(double x1, double x2, double r, double h0) {
  using K = FhanKernel;
  const double d = r * h0 * h0;
  const double a0 = h0 * x2;
  const double y = x1 + a0;
  const double a1 = std::sqrt(d * (d + 8.0 * std::abs(y)));
  const double a2 = a0 + K::Sgn(y) * (a1 - d) / 2.0;
  const double fy = K::Fsg(y, d);
  const double a = (a0 + y) * fy + a2 * (1.0 - fy);
  const double fa = K::Fsg(a, d);
  return -r * (a / d) * fa - r * K::Sgn(a) * (1.0 - fa);
}

}  // namespace vt::tlc
