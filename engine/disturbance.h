#pragma once
/// External disturbance b(t) (force level: N, N, N m) as a constant plus a sum of
/// harmonics per axis. The paper's eqs. (66)-(67) are presets of it. The
/// simulator applies it at acceleration level as M^-1 b(t) (SPEC section 3).
#include <array>
#include <vector>

#include "types.h"

namespace vt {

struct Harmonic {
  double omega{0.0};    ///< angular frequency (rad/s)
  double sin_amp{0.0};  ///< amplitude of sin(omega t)
  double cos_amp{0.0};  ///< amplitude of cos(omega t)
};

struct AxisSignal {
  double constant{0.0};
  std::vector<Harmonic> harmonics;
};

struct DisturbanceSpec {
  std::array<AxisSignal, 3> axes;  ///< surge (N), sway (N), yaw (N m)
};

/// No disturbance at all.
DisturbanceSpec NoDisturbance();
/// The paper's eq. (66) scaled by `scale` (1 for case 1, 10 for case 2, eq. (67)).
DisturbanceSpec PaperDisturbance(double scale);

void ValidateDisturbance(const DisturbanceSpec& d, const std::string& prefix);

/// b(t). Allocation-free.
Vec3 EvalDisturbance(const DisturbanceSpec& d, double t);

}  // namespace vt

namespace vt {

/// b(t) at the three RK4 stage times of one step, t, t + h/2 and t + h.
struct StageDisturbance {
  Vec3 start, mid, end;
};

/// Evaluates a DisturbanceSpec fast and allocation-free: harmonics sharing a
/// frequency (across all axes) share one sincos, and the stage times t + h/2,
/// t + h follow from t by the angle-addition formulas with precomputed
/// sin/cos(omega h/2), sin/cos(omega h): exact up to rounding, re-anchored at
/// every step so nothing accumulates. Agrees with EvalDisturbance to ~1e-15.
class DisturbanceGenerator {
 public:
  DisturbanceGenerator(const DisturbanceSpec& spec, double h);
  StageDisturbance Stages(double t) const;

 private:
  struct Frequency {
    double omega;
    double cos_half, sin_half, cos_full, sin_full;  ///< of omega h/2 and omega h
    Vec3 sin_amp{Vec3::Zero()}, cos_amp{Vec3::Zero()};
  };
  Vec3 constant_{Vec3::Zero()};
  std::vector<Frequency> frequencies_;
};

}  // namespace vt
