#pragma once
/// The built-in vessels: each a published 3-DOF model (docs/vessels.md gives
/// the derivation of every number) with the actuator limits a scenario built
/// on it uses. Users copy one and edit it.
#include <string>
#include <vector>

#include "types.h"
#include "vessel.h"

namespace vt {

struct VesselPreset {
  VesselParams params;
  Vec3 tau_max;        ///< actuator limits (N, N, N m) of the vessel's thrusters
  Vec3 tau_min;
  std::string source;  ///< where the numbers come from, one sentence
};

/// "cybership2", "otter", "supply", in display order.
std::vector<std::string> VesselNames();
/// Throws ConfigError(field, ...) for an unknown name.
VesselPreset FindVessel(const std::string& name, const std::string& field = "vessel");

}  // namespace vt
