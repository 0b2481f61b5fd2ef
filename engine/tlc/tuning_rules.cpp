#include "tuning_rules.h"

#include <algorithm>
#include <limits>

namespace vt::tlc {

double MinBandwidthRatio(const ParamValues& values) {
  double ratio = std::numeric_limits<double>::infinity();
  for (const BandwidthPair& p : kBandwidthPairs) ratio = std::min(ratio, values.Get(p.kinetic) / values.Get(p.kinematic));
  return ratio;
}

bool SatisfiesTuningRules(const ParamValues& values) { return MinBandwidthRatio(values) >= kMinBandwidthRatio; }

}  // namespace vt::tlc
