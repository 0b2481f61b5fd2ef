#include "reduced_eso.h"

#include <cmath>

namespace vt::tlc {

void ReducedEso::Reset(double h, const Vec3& nu0) {
  decay_ = std::exp(-p_.beta1 * h);
  c_ = (1.0 - decay_) / h;
  rho_ = -c_ * nu0;
}

}  // namespace vt::tlc
