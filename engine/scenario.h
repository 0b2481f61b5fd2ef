#pragma once
/// A scenario bundles everything but the controller: vessel, reference,
/// disturbance, theta, initial state, actuator limits, horizon T and step h.
/// `paper-case1` and `paper-case2` are the paper's study with the stand-ins
/// for its missing Tables 1 and 2 (docs/reproduction.md); `calm` is the same without any uncertainty; the
/// others put the other vessels on the other references (docs/scenarios.md).
/// Every field is plain data, so that ensembles can perturb copies.
#include <optional>
#include <string>
#include <vector>

#include "disturbance.h"
#include "reference.h"
#include "types.h"
#include "vessel.h"

namespace vt {

/// The largest number of steps one run may take (T / h).
inline constexpr long kMaxSteps = 10'000'000;

struct Scenario {
  std::string name;
  std::string description;
  VesselParams vessel;  ///< the plant
  /// The model the controller is given; empty = the plant's own (no model error).
  std::optional<VesselParams> controller_vessel;
  ReferenceSpec reference;
  DisturbanceSpec disturbance;
  Vec3 theta{Vec3::Zero()};
  Vec3 eta0{Vec3::Zero()};
  Vec3 nu0{Vec3::Zero()};
  Vec3 tau_max{Vec3::Constant(10.0)};
  Vec3 tau_min{Vec3::Constant(-10.0)};
  double T{300.0};            ///< horizon (s)
  double h{0.01};             ///< controller sample = plant step (s)
  double settle_time{60.0};   ///< max |e| is taken over t >= settle_time (s)
};

/// The names of the built-in scenarios, in display order.
std::vector<std::string> ScenarioNames();
/// A copy of a built-in scenario; throws ConfigError("scenario", ...) for an unknown name.
Scenario FindScenario(const std::string& name);
/// Throws ConfigError naming the field for anything the simulator cannot run.
void ValidateScenario(const Scenario& s);
/// The controller's model: controller_vessel, or the plant's vessel.
const VesselParams& ControllerModel(const Scenario& s);
/// Number of plant steps round(T / h).
long StepCount(const Scenario& s);

}  // namespace vt
