#pragma once
/// The names of tlc's per-axis loop parameters (AxisParamName: axis j = 0, 1,
/// 2 is x / surge, y / sway, psi / yaw, its names end in j + 1, "omega_11" is
/// the kinematic bandwidth in x). The schema, the controller, the baselines'
/// bandwidth rule, the tuning rules and the study all name them through these.
#include <string>

#include "../param_schema.h"

namespace vt::tlc {

inline constexpr int kAxes = 3;

/// omega_1j: kinematic (position) loop bandwidth, eq. (24).
inline std::string KinematicBandwidth(int axis) { return AxisParamName("omega_1", axis); }
/// xi_1j: kinematic loop damping.
inline std::string KinematicDamping(int axis) { return AxisParamName("xi_1", axis); }
/// omega_2j: kinetic (velocity) loop bandwidth, eq. (33).
inline std::string KineticBandwidth(int axis) { return AxisParamName("omega_2", axis); }
/// xi_2j: kinetic loop damping.
inline std::string KineticDamping(int axis) { return AxisParamName("xi_2", axis); }

}  // namespace vt::tlc
