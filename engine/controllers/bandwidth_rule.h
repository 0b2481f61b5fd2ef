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
/// The context (../gain_context.h) lies below both tlc and the baselines; this
/// file reads tlc's schema, so engine/controllers includes engine/tlc and never
/// the other way.
#include "../gain_context.h"
#include "../types.h"

namespace vt {

struct StudyBandwidths {
  Axis3 xi1;   ///< kinematic damping per axis x, y, psi
  Axis3 w1;    ///< kinematic bandwidth (rad/s)
  Axis3 xi2;   ///< kinetic damping per axis surge, sway, yaw
  Axis3 w2;    ///< kinetic bandwidth (rad/s)
  double k_pd; ///< pseudo-differentiator bandwidth (rad/s)
};

/// tlc's default bandwidths for the study (read from tlc's schema).
const StudyBandwidths& TlcDefaultBandwidths();
/// The same divided by the context's time scale.
StudyBandwidths ScaledBandwidths(const GainContext& ctx);

}  // namespace vt
