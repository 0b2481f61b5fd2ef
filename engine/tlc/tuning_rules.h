#pragma once
/// The paper's tuning rule of section V.A (1) as data the tuner can use: the
/// kinetic loop's bandwidth must be at least three times the kinematic loop's,
/// per axis (singular-perturbation time-scale separation):
///   omega_2j >= 3 omega_1j,  j = 1 (x / surge), 2 (y / sway), 3 (psi / yaw).
/// A constraint for NLopt: c_j(x) = 3 omega_1j - omega_2j <= 0.
#include <array>

#include "../param_schema.h"

namespace vt::tlc {

struct BandwidthPair {
  const char* kinetic;    ///< numerator: omega_2j
  const char* kinematic;  ///< denominator: omega_1j
};

inline constexpr double kMinBandwidthRatio = 3.0;
inline constexpr std::array<BandwidthPair, 3> kBandwidthPairs{{
    {"omega_21", "omega_11"},
    {"omega_22", "omega_12"},
    {"omega_23", "omega_13"},
}};

/// min_j omega_2j / omega_1j for the given values.
double MinBandwidthRatio(const ParamValues& values);
/// MinBandwidthRatio(values) >= kMinBandwidthRatio.
bool SatisfiesTuningRules(const ParamValues& values);

}  // namespace vt::tlc
