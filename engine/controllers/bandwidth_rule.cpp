#include "bandwidth_rule.h"

namespace vt {

const StudyBandwidths& TlcDefaultBandwidths() {
  // Copied from tlc's parameter schema defaults (omega_1j, xi_1j, omega_2j,
  // xi_2j, pd_k); the study test fails when the two drift apart.
  static const StudyBandwidths b{
      {1.0, 1.0, 1.0}, {0.5, 0.5, 0.5}, {1.0, 1.0, 1.0}, {2.0, 2.0, 2.0}, 4.0,
  };
  return b;
}

}  // namespace vt
