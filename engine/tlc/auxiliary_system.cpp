#include "auxiliary_system.h"

namespace vt::tlc {

void AuxiliarySystem::Advance(const Vec3& dtau, const Vec3& e2, double h) {
  const double norm2 = zeta_.squaredNorm();
  if (norm2 > p_.sigma * p_.sigma) {
    const double s = e2.cwiseProduct(dtau).cwiseAbs().sum() + 0.5 * dtau.squaredNorm();
    zeta_ = (zeta_ + h * dtau) / (1.0 + h * (p_.k_zeta + s / norm2));
  } else if (p_.inside == BallMode::kLeave) {
    zeta_ = (zeta_ + h * dtau) / (1.0 + h * p_.k_zeta);
  }
}

}  // namespace vt::tlc
