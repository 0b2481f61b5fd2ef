#pragma once
/// The default-gain rule (docs/controllers.md, "Gains that follow the vessel").
///
/// Fairness: every baseline's default gains give its nominal error dynamics,
/// linearised about the reference with no disturbance, the closed-loop
/// bandwidths of `tlc`'s defaults:
///   kinematic (position) loop: s^2 + 2 xi1 w1 s + w1^2   (eqs. (23)-(24))
///   kinetic (velocity) loop:   bandwidth w2              (eqs. (32)-(33))
///   virtual-control derivative: first-order filter at tlc's pseudo-differentiator
///   bandwidth k of G(s) = k s / (s + k)                  (eq. (27))
///
/// Vessel and mission: those bandwidths are tlc's schema defaults (set for
/// CyberShip II, L = 1.255 m) divided by the vessel's Froude time scale
/// sqrt(L / 1.255 m), so a ship 60 times longer gets loops sqrt(60) times
/// slower, as its own dynamics are; gains in force units follow the model's
/// masses and damping; force-valued settings scale with the actuator limit
/// (tau_max / 10 N); tlc's NTD acceleration bound r1 follows the reference's
/// peak speed and acceleration. For CyberShip II on the paper's circle with
/// |tau| <= 10 and h = 0.01 s every factor is exactly 1: the paper's defaults.
#include "../scenario.h"
#include "../types.h"
#include "../vessel.h"

namespace vt {

struct StudyBandwidths {
  Axis3 xi1;   ///< kinematic damping per axis x, y, psi
  Axis3 w1;    ///< kinematic bandwidth (rad/s)
  Axis3 xi2;   ///< kinetic damping per axis surge, sway, yaw
  Axis3 w2;    ///< kinetic bandwidth (rad/s)
  double k_pd; ///< pseudo-differentiator bandwidth (rad/s)
};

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

/// tlc's default bandwidths for the study (read from tlc's schema).
const StudyBandwidths& TlcDefaultBandwidths();
/// The same divided by the context's time scale.
StudyBandwidths ScaledBandwidths(const GainContext& ctx);
/// base * factor, exactly base when factor is 1 (so the study's defaults keep every bit).
inline double Scaled(double base, double factor) { return factor == 1.0 ? base : base * factor; }

}  // namespace vt
