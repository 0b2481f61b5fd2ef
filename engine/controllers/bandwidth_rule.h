#pragma once
/// The comparison study's fairness rule (docs/controllers.md): every baseline's
/// default gains give its nominal error dynamics, linearised about the
/// reference with no disturbance, the closed-loop bandwidths of `tlc`'s
/// defaults:
///   kinematic (position) loop: s^2 + 2 xi1 w1 s + w1^2   (eqs. (23)-(24))
///   kinetic (velocity) loop:   bandwidth w2              (eqs. (32)-(33))
///   virtual-control derivative: first-order filter at tlc's pseudo-differentiator
///   bandwidth k of G(s) = k s / (s + k)                  (eq. (27))
/// The numbers are read from tlc's schema defaults (omega_1j, xi_1j, omega_2j, xi_2j, k_pd).
#include "../types.h"

namespace vt {

struct StudyBandwidths {
  Axis3 xi1;   ///< kinematic damping per axis x, y, psi
  Axis3 w1;    ///< kinematic bandwidth (rad/s)
  Axis3 xi2;   ///< kinetic damping per axis surge, sway, yaw
  Axis3 w2;    ///< kinetic bandwidth (rad/s)
  double k_pd; ///< pseudo-differentiator bandwidth (rad/s)
};

/// tlc's default bandwidths, the targets of every baseline's default gains.
const StudyBandwidths& TlcDefaultBandwidths();

}  // namespace vt
