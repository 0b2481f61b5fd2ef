#include "vessels.h"

#include "config_error.h"

namespace vt {
namespace {

VesselPreset CyberShip2() {
  VesselPreset p;
  p.params = VesselParams{};
  p.tau_max = Vec3::Constant(10.0);
  p.tau_min = Vec3::Constant(-10.0);
  p.source =
      "CyberShip II (1:70 supply-ship model, L = 1.255 m), Skjetne, Smogeli and Fossen (2004), as the "
      "paper's Table 1; limits |tau| <= 10 of the paper's study";
  return p;
}

// Fossen's Python Vehicle Simulator, vehicles/otter.py (Otter USV, L = 2 m,
// 55 kg hull + 25 kg payload), reduced to surge, sway and yaw: rows and
// columns (1, 2, 6) of M = M_RB + M_A at the origin, the linear damping of
// otter.py (X_u from 24.4 g / U_max, Y_v and N_r from 1 s time constants), and
// the quadratic damping of its yaw term (10 N_r |r| r) plus its cross-flow
// drag strip integral at r = 0 (sway) and v = 0 (yaw).
VesselPreset Otter() {
  VesselPreset p;
  VesselParams& v = p.params;
  v.name = "otter";
  v.m11 = 85.5;
  v.m22 = 162.5;
  v.m33 = 42.651450195;
  v.m23 = 12.25;
  v.m32 = 12.25;
  v.d11 = 77.554432348;
  v.d22 = 162.5;
  v.d23 = 0.0;
  v.d32 = 0.0;
  v.d33 = 42.651450195;
  v.d11q = 0.0;
  v.d22q = 211.084474262;
  v.d33q = 426.514501953 + 60.812431871;
  v.length = 2.0;
  // Two propellers at y = +-0.395 m, 119.7 N ahead and 66.7 N astern each.
  // The Otter has no sway actuator: the +-50 N sway limit is a stated
  // assumption (a small tunnel thruster) so that fully actuated 3-DOF
  // controllers apply; set tau_max[1] = tau_min[1] = 0 for the real boat.
  p.tau_max = Vec3(239.364, 50.0, 73.624);
  p.tau_min = Vec3(-133.416, -50.0, -73.624);
  p.source =
      "Maritime Robotics Otter USV from Fossen's Python Vehicle Simulator (otter.py, Fossen 2021 Handbook, 2nd "
      "ed.), reduced to surge-sway-yaw; sway thrust +-50 N assumed";
  return p;
}

// Fossen's Python Vehicle Simulator, vehicles/supply.py: the offshore supply
// vessel (L = 76.2 m, m = 6000 t) identified by Fossen, Sagatun and Sorensen
// (1996), in Bis-normalised form M = m T^-1 M'' T^-1, D = m sqrt(g / L) T^-1 D'' T^-1,
// T^-1 = diag(1, 1, L).
VesselPreset Supply() {
  VesselPreset p;
  VesselParams& v = p.params;
  v.name = "supply";
  v.m11 = 6764400.0;
  v.m22 = 11341200.0;
  v.m33 = 4452378192.0;
  v.m23 = -34015680.0;
  v.m32 = -34015680.0;
  v.d11 = 77071.053422;
  v.d22 = 254678.927928;
  v.d23 = -2034159.132890;
  v.d32 = -672584.874585;
  v.d33 = 385007267.623196;
  v.length = 76.2;
  // Thrust K n |n| of supply.py's six thrusters at their RPM limits, each axis
  // alone: two main propellers (2 x 31.2 x 160^2 N), four tunnel thrusters
  // (4 x 3.2 x 250^2 N) and their yaw moment (lever arms 30, 22, 22, 30 m).
  p.tau_max = Vec3(1597440.0, 800000.0, 20800000.0);
  p.tau_min = -p.tau_max;
  p.source =
      "Offshore supply vessel of Fossen, Sagatun and Sorensen (1996), Control Eng. Practice 4(3), as in Fossen's "
      "Python Vehicle Simulator (supply.py); limits from its thruster layout";
  return p;
}

}  // namespace

std::vector<std::string> VesselNames() { return {"cybership2", "otter", "supply"}; }

VesselPreset FindVessel(const std::string& name, const std::string& field) {
  if (name == "cybership2") return CyberShip2();
  if (name == "otter") return Otter();
  if (name == "supply") return Supply();
  throw ConfigError(field, "unknown vessel '" + name + "' (known: cybership2, otter, supply)");
}

}  // namespace vt
