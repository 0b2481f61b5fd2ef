#pragma once
/// Reference trajectories eta_d(t) with their first two derivatives, all
/// analytic (docs/model.md, "References"). The paper's is the circle
/// x_d = R sin(w t), y_d = R (1 - cos(w t)), psi_d = w t with R = 2.5 m, w = 0.02 rad/s.
#include <array>
#include <string>
#include <vector>

#include "types.h"

namespace vt {

struct Waypoint {
  double x{0.0};  ///< (m), earth frame
  double y{0.0};  ///< (m)
};

/// One row of a table reference (t, x, y, psi).
struct ReferenceRow {
  double t{0.0};    ///< (s), strictly increasing
  double x{0.0};    ///< (m)
  double y{0.0};    ///< (m)
  double psi{0.0};  ///< (rad); unwrapped on load so consecutive rows differ by less than pi
};

struct ReferenceSpec {
  enum class Kind { kCircle, kLine, kPoint, kLemniscate, kWaypoints, kLawnmower, kTable };
  Kind kind{Kind::kCircle};
  // Circle: centre (x0, y0 + radius) so that it starts at (x0, y0) heading along +x.
  // Lemniscate: x = a sin(w t), y = (a / 2) sin(2 w t) with a = radius, w = rate,
  // rotated by psi0 about (x0, y0); heading along the tangent.
  double radius{2.5};  ///< circle radius / lemniscate half-length a (m)
  double rate{0.02};   ///< angular rate along the circle / lemniscate (rad/s)
  // Line: start (x0, y0), speed along heading; Point: (x0, y0, psi0).
  double x0{0.0};       ///< start / station x (m)
  double y0{0.0};       ///< start / station y (m)
  double psi0{0.0};     ///< start / station heading (rad)
  double speed{0.05};   ///< line / waypoint / survey speed (m/s)
  // Waypoints: from (x0, y0) through the list at `speed`, smoothed by the
  // critically damped third-order reference model with time constant `smoothing`.
  std::vector<Waypoint> waypoints;
  double smoothing{5.0};  ///< waypoint / survey smoothing time constant (s)
  // Lawn-mower survey from (x0, y0) along psi0: `legs` parallel legs of
  // `leg_length`, `spacing` apart, turning left first; a waypoint path.
  double leg_length{20.0};  ///< survey leg length (m)
  double spacing{5.0};      ///< distance between survey legs (m)
  int legs{4};              ///< number of survey legs
  // Table: natural cubic splines through (t, x, y, psi), from the first row's
  // time to the last's; held (zero derivatives) outside that span.
  std::vector<ReferenceRow> table;
};

struct ReferenceSample {
  Vec3 eta;       ///< eta_d
  Vec3 eta_dot;   ///< d/dt eta_d
  Vec3 eta_ddot;  ///< d^2/dt^2 eta_d
};

/// "circle", "line", "point", "lemniscate", "waypoints", "lawnmower", "table".
const char* ReferenceKindName(ReferenceSpec::Kind kind);
/// Throws ConfigError(field, ...) for an unknown name.
ReferenceSpec::Kind ParseReferenceKind(const std::string& name, const std::string& field);
void ValidateReference(const ReferenceSpec& r, const std::string& prefix);
/// The survey's corner points (the waypoint list a lawn-mower path follows).
std::vector<Waypoint> LawnmowerWaypoints(const ReferenceSpec& r);

/// eta_d(t) and its derivatives. Construction does the set-up (trigonometry,
/// the waypoint schedule, spline coefficients); At() allocates nothing.
class ReferenceGenerator {
 public:
  explicit ReferenceGenerator(const ReferenceSpec& spec);
  ReferenceSample At(double t) const;

 private:
  /// A change of the schedule's velocity (or heading) at time t.
  struct Breakpoint {
    double t;
    double dvx, dvy, dpsi;
  };
  /// One spline interval [t, t_next): value a + b s + c s^2 + d s^3, s = time - t.
  struct Cubic {
    double a, b, c, d;
  };
  ReferenceSample Schedule(double t) const;
  ReferenceSample Table(double t) const;

  ReferenceSpec spec_;
  double cos_psi0_, sin_psi0_;
  double psi_start_{0.0};
  std::vector<Breakpoint> breakpoints_;
  std::vector<double> knots_;
  Vec3 table_first_{Vec3::Zero()}, table_last_{Vec3::Zero()};  ///< with psi unwrapped
  std::vector<std::array<Cubic, 3>> cubics_;  ///< per interval, for x, y, psi
};

ReferenceSample EvalReference(const ReferenceSpec& r, double t);

}  // namespace vt
