#include "pseudo_differentiator.h"

#include <cmath>

namespace vt::tlc {

void PseudoDifferentiator::Reset(double h, const Vec3& u0) {
  const double kh = p_.k * h;
  decay_ = std::exp(-kh);
  // g = 1 - (1 - E) / (k h); its series kh/2 - (kh)^2/6 avoids cancellation for tiny k h.
  g_ = kh > 1e-6 ? 1.0 - (1.0 - decay_) / kh : kh / 2.0 - kh * kh / 6.0;
  input_gain_ = decay_ * g_ + 1.0 - decay_ - g_;
  s_ = (1.0 - g_) * u0;  // x(0) = u0
}

}  // namespace vt::tlc
