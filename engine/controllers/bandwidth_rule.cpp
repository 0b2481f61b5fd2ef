#include "bandwidth_rule.h"

#include "../tlc/param_names.h"
#include "../tlc/tlc_controller.h"

namespace vt {

const StudyBandwidths& TlcDefaultBandwidths() {
  // Read from tlc's schema, so the baselines follow when tlc's defaults change.
  static const StudyBandwidths b = [] {
    const ParamValues tlc = ParamValues::Resolve(TlcController::Schema(), {});
    StudyBandwidths out{};
    for (int j = 0; j < 3; ++j) {
      out.xi1[j] = tlc.Get(tlc::KinematicDamping(j));
      out.w1[j] = tlc.Get(tlc::KinematicBandwidth(j));
      out.xi2[j] = tlc.Get(tlc::KineticDamping(j));
      out.w2[j] = tlc.Get(tlc::KineticBandwidth(j));
    }
    out.k_pd = tlc.Get("k_pd");
    return out;
  }();
  return b;
}

StudyBandwidths ScaledBandwidths(const GainContext& ctx) {
  StudyBandwidths b = TlcDefaultBandwidths();
  const double f = 1.0 / ctx.time_scale;
  for (int j = 0; j < 3; ++j) {
    b.w1[j] = Scaled(b.w1[j], f);
    b.w2[j] = Scaled(b.w2[j], f);
  }
  b.k_pd = Scaled(b.k_pd, f);
  return b;
}

}  // namespace vt
