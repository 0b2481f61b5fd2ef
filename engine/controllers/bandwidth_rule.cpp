#include "bandwidth_rule.h"

#include "../tlc/tlc_controller.h"

namespace vt {

const StudyBandwidths& TlcDefaultBandwidths() {
  // Read from tlc's schema, so the baselines follow when tlc's defaults change.
  static const StudyBandwidths b = [] {
    const ParamValues tlc = ParamValues::Resolve(TlcController::Schema(), {});
    StudyBandwidths out{};
    for (int j = 0; j < 3; ++j) {
      const std::string n = std::to_string(j + 1);
      out.xi1[j] = tlc.Get("xi_1" + n);
      out.w1[j] = tlc.Get("omega_1" + n);
      out.xi2[j] = tlc.Get("xi_2" + n);
      out.w2[j] = tlc.Get("omega_2" + n);
    }
    out.k_pd = tlc.Get("k_pd");
    return out;
  }();
  return b;
}

}  // namespace vt
