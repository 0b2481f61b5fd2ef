#pragma once
/// What a controller's default gains are derived from: the vessel, the
/// reference's pace, the actuator limits and the step of a scenario
/// (docs/controllers.md, "Gains that follow the vessel"). tlc derives its
/// defaults from it, and the baselines theirs from it and tlc's defaults
/// (controllers/bandwidth_rule.h).
#include "scenario.h"
#include "types.h"
#include "vessel.h"

namespace vt {

/// What a controller's default gains are derived from.
struct GainContext {
  VesselParams model;            ///< the controller's model (never the plant's)
  double time_scale{1.0};        ///< sqrt(length / 1.255 m); bandwidths are divided by it
  double ref_speed{0.05};        ///< peak |(x_d, y_d)'| over the horizon (m/s)
  double ref_accel{0.001};       ///< peak |(x_d, y_d)''| over the horizon (m/s^2)
  Vec3 force_scale{Vec3::Ones()};  ///< min(tau_max, -tau_min) / 10 N per axis
  double h{0.01};                ///< sample period (s)
};

/// The paper's study: CyberShip II, the 2.5 m circle at 0.02 rad/s, |tau| <= 10, h = 0.01 s.
const GainContext& StudyGainContext();
/// The context of a scenario (its controller model, reference, limits and step).
GainContext GainContextFor(const Scenario& s);
/// base * factor, exactly base when factor is 1 (so the study's defaults keep every bit).
inline double Scaled(double base, double factor) { return factor == 1.0 ? base : base * factor; }

}  // namespace vt
