#include "mlp_network.h"

#include <cmath>

namespace vt::tlc {

void MlpNetwork::Reset(double h) {
  law_.Configure(p_.kappa * p_.gamma1, h);
  phi_hat_ = 0.0;
}

double MlpNetwork::BasisNormSquared(const Vec3& z) const {
  // Theta_i^2 = exp(-||Z - c_i||^2 / b^2).
  const double inv_b2 = 1.0 / (p_.width * p_.width);
  double sum = 0.0;
  for (int i = 0; i < p_.nodes; ++i) {
    const double c = p_.nodes == 1 ? 0.0 : p_.centre_span * (-1.0 + 2.0 * i / (p_.nodes - 1));
    sum += std::exp(-(z - Vec3::Constant(c)).squaredNorm() * inv_b2);
  }
  return sum;
}

}  // namespace vt::tlc
