#include "mlp_network.h"

#include <algorithm>
#include <cmath>

namespace vt::tlc {

MlpNetwork::MlpNetwork(const Params& p)
    : p_(p), nodes_(std::clamp(p.nodes, 0, kMaxNodes)), inv_b2_(1.0 / (p.width * p.width)) {
  for (int i = 0; i < nodes_; ++i) {
    centre_[i] = p_.nodes == 1 ? 0.0 : p_.centre_span * (-1.0 + 2.0 * i / (p_.nodes - 1));
  }
}

void MlpNetwork::Reset(double h) {
  law_.Configure(p_.kappa * p_.gamma1, h);
  phi_hat_ = 0.0;
}

double MlpNetwork::BasisNormSquared(const Vec3& z) const {
  // Theta_i^2 = exp(-||Z - c_i||^2 / b^2).
  double sum = 0.0;
  for (int i = 0; i < nodes_; ++i) sum += std::exp(-(z - Vec3::Constant(centre_[i])).squaredNorm() * inv_b2_);
  return sum;
}

}  // namespace vt::tlc
