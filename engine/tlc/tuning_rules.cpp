#include "tuning_rules.h"

#include "param_names.h"

namespace vt::tlc {

std::vector<RatioRule> TuningRules() {
  RatioRule bandwidth{"kinetic_bandwidth_ratio", "kinetic loop bandwidth omega_2j over kinematic omega_1j, per axis",
                      {}};
  for (int j = 0; j < kAxes; ++j) bandwidth.pairs.emplace_back(KineticBandwidth(j), KinematicBandwidth(j));
  return {bandwidth};
}

}  // namespace vt::tlc
