#pragma once
/// The paper's tuning rule of section V.A (1) as a rule the tuner can apply:
/// the kinetic loop's bandwidth must be a multiple of the kinematic loop's,
/// per axis (singular-perturbation time-scale separation; the paper asks for 3):
///   omega_2j >= r omega_1j,  j = 1 (x / surge), 2 (y / sway), 3 (psi / yaw).
/// tlc's registry entry carries it as "kinetic_bandwidth_ratio".
#include <vector>

#include "../param_schema.h"

namespace vt::tlc {

/// The ratio the paper asks for.
inline constexpr double kMinBandwidthRatio = 3.0;

/// tlc's named rules: kinetic_bandwidth_ratio = omega_2j / omega_1j per axis.
std::vector<RatioRule> TuningRules();

}  // namespace vt::tlc
