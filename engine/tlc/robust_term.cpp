#include "robust_term.h"

#include <cmath>

namespace vt::tlc {

Vec3 RobustTerm::Output(const Vec3& psi2) const {
  Vec3 s;
  for (int i = 0; i < 3; ++i) {
    s(i) = p_.eps > 0.0 ? std::tanh(psi2(i) / p_.eps) : static_cast<double>((psi2(i) > 0.0) - (psi2(i) < 0.0));
  }
  return omega_hat_.cwiseProduct(s);
}

}  // namespace vt::tlc
