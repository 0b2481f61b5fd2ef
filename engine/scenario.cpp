#include "scenario.h"

#include <cmath>
#include <numbers>

#include "config_error.h"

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

void RequireVec(const std::string& field, const Vec3& v, double lo, double hi) {
  for (int i = 0; i < 3; ++i) RequireFiniteInRange(field + "[" + std::to_string(i) + "]", v(i), lo, hi);
}

}  // namespace

std::vector<std::string> ScenarioNames() { return {"paper-case1", "paper-case2", "calm"}; }

Scenario FindScenario(const std::string& name) {
  if (name == "paper-case1") return PaperCase1();
  if (name == "paper-case2") return PaperCase2();
  if (name == "calm") return Calm();
  throw ConfigError("scenario", "unknown scenario '" + name + "' (known: paper-case1, paper-case2, calm)");
}

long StepCount(const Scenario& s) { return std::lround(s.T / s.h); }

void ValidateScenario(const Scenario& s) {
  ValidateVessel(s.vessel, "vessel");
  ValidateReference(s.reference, "reference");
  ValidateDisturbance(s.disturbance, "disturbance");
  RequireVec("theta", s.theta, -100.0, 100.0);
  RequireVec("eta0", s.eta0, -1e6, 1e6);
  RequireVec("nu0", s.nu0, -1e3, 1e3);
  RequireVec("tau_max", s.tau_max, 0.0, 1e9);
  RequireVec("tau_min", s.tau_min, -1e9, 0.0);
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
