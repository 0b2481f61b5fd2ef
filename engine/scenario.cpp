#include "scenario.h"

#include <cmath>
#include <numbers>

#include "config_error.h"
#include "vessels.h"

namespace vt {
namespace {

Scenario PaperStudy() {
  Scenario s;
  s.reference = ReferenceSpec{};  // x_d = 2.5 sin(0.02t), y_d = 2.5 (1 - cos(0.02t)), psi_d = 0.02t
  s.eta0 = Vec3(0.5, 0.5, std::numbers::pi / 6.0);
  s.nu0 = Vec3::Zero();
  s.tau_max = Vec3::Constant(10.0);
  s.tau_min = Vec3::Constant(-10.0);
  s.T = 300.0;
  s.h = 0.01;
  return s;
}

Scenario PaperCase1() {
  Scenario s = PaperStudy();
  s.name = "paper-case1";
  s.description = "Paper case 1: theta = 0.6 I, disturbance of eq. (66)";
  s.theta = Vec3::Constant(0.6);
  s.disturbance = PaperDisturbance(1.0);
  return s;
}

Scenario PaperCase2() {
  Scenario s = PaperStudy();
  s.name = "paper-case2";
  s.description = "Paper case 2: theta = 6 I, disturbance of eq. (67) (10 x case 1)";
  s.theta = Vec3::Constant(6.0);
  s.disturbance = PaperDisturbance(10.0);
  return s;
}

Scenario Calm() {
  Scenario s = PaperStudy();
  s.name = "calm";
  s.description = "The paper's circle without disturbance or unmodeled dynamics";
  return s;
}

/// A scenario on a built-in vessel with its actuator limits.
Scenario OnVessel(const std::string& vessel) {
  const VesselPreset p = FindVessel(vessel);
  Scenario s;
  s.vessel = p.params;
  s.tau_max = p.tau_max;
  s.tau_min = p.tau_min;
  return s;
}

Scenario OtterLemniscate() {
  Scenario s = OnVessel("otter");
  s.name = "otter-lemniscate";
  s.description = "Otter USV on a 60 m x 30 m figure-eight at up to 1 m/s";
  s.reference.kind = ReferenceSpec::Kind::kLemniscate;
  s.reference.radius = 30.0;
  s.reference.rate = 1.0 / (30.0 * std::numbers::sqrt2);  // peak speed a w sqrt(2) = 1 m/s at the crossing
  s.eta0 = Vec3(1.0, -1.0, 0.5);
  s.T = 300.0;
  return s;
}

Scenario SupplyWaypoints() {
  Scenario s = OnVessel("supply");
  s.name = "supply-waypoints";
  s.description = "Offshore supply vessel through four waypoints at 1 m/s";
  s.reference.kind = ReferenceSpec::Kind::kWaypoints;
  s.reference.speed = 1.0;
  s.reference.smoothing = 20.0;
  s.reference.waypoints = {{200.0, 0.0}, {200.0, 150.0}, {0.0, 150.0}, {0.0, 300.0}};
  s.eta0 = Vec3(-5.0, 5.0, 0.1);
  s.T = 800.0;
  s.h = 0.05;
  return s;
}

Scenario CyberShip2Survey() {
  Scenario s = OnVessel("cybership2");
  s.name = "cybership2-survey";
  s.description = "CyberShip II on a lawn-mower survey: 4 legs of 10 m, 2 m apart, at 0.1 m/s";
  s.reference.kind = ReferenceSpec::Kind::kLawnmower;
  s.reference.speed = 0.1;
  s.reference.smoothing = 5.0;
  s.reference.leg_length = 10.0;
  s.reference.spacing = 2.0;
  s.reference.legs = 4;
  s.eta0 = Vec3(0.3, -0.3, 0.2);
  s.T = 500.0;
  return s;
}

Scenario CyberShip2Table() {
  Scenario s = OnVessel("cybership2");
  s.name = "cybership2-table";
  s.description = "CyberShip II on a tabulated (t, x, y, psi) path through splines";
  s.reference.kind = ReferenceSpec::Kind::kTable;
  s.reference.table = {{0.0, 0.0, 0.0, 0.0},   {50.0, 4.0, 0.5, 0.2},   {100.0, 8.0, 3.0, 0.8},
                       {150.0, 9.0, 7.0, 1.6}, {200.0, 7.0, 10.0, 2.4}, {250.0, 3.0, 11.0, 3.0},
                       {300.0, 0.0, 11.0, 3.1}};
  s.eta0 = Vec3(0.3, -0.3, 0.1);
  s.T = 300.0;
  return s;
}

void RequireVec(const std::string& field, const Vec3& v, double lo, double hi) {
  for (int i = 0; i < 3; ++i) RequireFiniteInRange(field + "[" + std::to_string(i) + "]", v(i), lo, hi);
}

struct BuiltIn {
  const char* name;
  Scenario (*make)();
};
constexpr BuiltIn kBuiltIns[] = {
    {"paper-case1", PaperCase1},          {"paper-case2", PaperCase2},
    {"calm", Calm},                       {"otter-lemniscate", OtterLemniscate},
    {"supply-waypoints", SupplyWaypoints}, {"cybership2-survey", CyberShip2Survey},
    {"cybership2-table", CyberShip2Table},
};

}  // namespace

std::vector<std::string> ScenarioNames() {
  std::vector<std::string> out;
  for (const BuiltIn& b : kBuiltIns) out.push_back(b.name);
  return out;
}

Scenario FindScenario(const std::string& name) {
  std::string known;
  for (const BuiltIn& b : kBuiltIns) {
    if (name == b.name) return b.make();
    known += (known.empty() ? "" : ", ") + std::string(b.name);
  }
  throw ConfigError("scenario", "unknown scenario '" + name + "' (known: " + known + ")");
}

const VesselParams& ControllerModel(const Scenario& s) {
  return s.controller_vessel ? *s.controller_vessel : s.vessel;
}

long StepCount(const Scenario& s) { return std::lround(s.T / s.h); }

void ValidateScenario(const Scenario& s) {
  ValidateVessel(s.vessel, "vessel");
  if (s.controller_vessel) ValidateVessel(*s.controller_vessel, "controller_vessel");
  ValidateReference(s.reference, "reference");
  ValidateDisturbance(s.disturbance, "disturbance");
  RequireVec("theta", s.theta, -100.0, 100.0);
  RequireVec("eta0", s.eta0, -1e6, 1e6);
  RequireVec("nu0", s.nu0, -1e3, 1e3);
  RequireVec("tau_max", s.tau_max, 0.0, 1e12);
  RequireVec("tau_min", s.tau_min, -1e12, 0.0);
  if (s.h <= 0.0) throw ConfigError("h", "must be > 0, got " + FormatNumber(s.h));
  RequireFiniteInRange("h", s.h, 1e-6, 1.0);
  RequireFiniteInRange("T", s.T, s.h, 1e9);
  if (s.T / s.h > static_cast<double>(kMaxSteps)) {
    throw ConfigError("T", "T / h = " + FormatNumber(s.T / s.h) + " steps exceeds the budget of " +
                               std::to_string(kMaxSteps));
  }
  RequireFiniteInRange("settle_time", s.settle_time, 0.0, 1e9);
}

}  // namespace vt
