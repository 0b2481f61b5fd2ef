#include "record.h"

namespace vt {

const std::array<std::string_view, kChannelCount>& ChannelNames() {
  static const std::array<std::string_view, kChannelCount> names = {
      "t",      "x",      "y",      "psi",    "x_d",    "y_d",    "psi_d",  "x_f",     "y_f",
      "psi_f",  "u",      "v",      "r",      "u_c",    "v_c",    "r_c",    "tau_o1",  "tau_o2",
      "tau_o3", "tau1",   "tau2",   "tau3",   "d1",     "d2",     "d3",     "d_hat1",  "d_hat2",
      "d_hat3", "xi1",    "xi2",    "xi3",    "xi_hat1", "xi_hat2", "xi_hat3", "zeta1", "zeta2",
      "zeta3",  "phi_hat", "omega_hat1", "omega_hat2", "omega_hat3"};
  return names;
}

void Record::Allocate(size_t n) {
  // Each channel sized in place (no copies of a prototype vector).
  channels.resize(kChannelCount);
  for (auto& c : channels) c.assign(n, 0.0);
  samples = n;
}

}  // namespace vt
