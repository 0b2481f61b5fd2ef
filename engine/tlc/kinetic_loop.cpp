#include "kinetic_loop.h"

namespace vt::tlc {

KineticLoop::Gains KineticLoop::PiGains(const Mat3& a2) const {
  const Mat3 m = MassMatrix(model_);  // B2^-1
  return {m * (a2 - spectrum_.H2()), -m * spectrum_.H1()};
}

void KineticLoop::Advance(double h, const Vec3& dtau) {
  for (int j = 0; j < 3; ++j) {
    const bool winds_up = p_.conditional_integration && tel_.error(j) * dtau(j) > 0.0;
    if (!winds_up) tel_.integral(j) += h * tel_.error(j);
  }
}

const Vec3& KineticLoop::Law(const Vec3& nu, const Vec3& nu_c, const Vec3& nu_c_dot) {
  tel_.tau_bar = MassTimes(model_, nu_c_dot - NominalDrift(model_, nu_c));
  tel_.error = nu - nu_c;
  // -K_P2 E2 - K_I2 int E2 of (34) for their structure: B2^-1 = M and H21, H22
  // are diagonal, so
  //   K_P2 E2 + K_I2 int E2 = M (A2 E2 + a2 .* E2 + a1 .* int E2)
  // (MassTimes takes the element-wise product when M is diagonal).
  const Vec3& e = tel_.error;
  tel_.tau_k = tel_.tau_bar - MassTimes(model_, A2(nu_c) * e + spectrum_.a2.cwiseProduct(e) +
                                                    spectrum_.a1.cwiseProduct(tel_.integral));
  return tel_.tau_k;
}

}  // namespace vt::tlc
