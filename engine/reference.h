#pragma once
/// Reference trajectories eta_d(t) with their first two derivatives, all
/// analytic. The paper's is the circle x_d = R sin(w t), y_d = R (1 - cos(w t)),
/// psi_d = w t with R = 2.5 m, w = 0.02 rad/s.
#include <string>

#include "types.h"

namespace vt {

struct ReferenceSpec {
  enum class Kind { kCircle, kLine, kPoint };
  Kind kind{Kind::kCircle};
  // Circle: centre (x0, y0 + radius) so that it starts at (x0, y0) heading along +x.
  double radius{2.5};  ///< circle radius (m)
  double rate{0.02};   ///< angular rate along the circle (rad/s); heading psi_d = psi0 + rate t
  // Line: start (x0, y0), speed along heading; Point: (x0, y0, psi0).
  double x0{0.0};       ///< start / station x (m)
  double y0{0.0};       ///< start / station y (m)
  double psi0{0.0};     ///< start / station heading (rad)
  double speed{0.05};   ///< line speed (m/s)
};

struct ReferenceSample {
  Vec3 eta;       ///< eta_d
  Vec3 eta_dot;   ///< d/dt eta_d
  Vec3 eta_ddot;  ///< d^2/dt^2 eta_d
};

/// "circle", "line", "point".
const char* ReferenceKindName(ReferenceSpec::Kind kind);
/// Throws ConfigError(field, ...) for an unknown name.
ReferenceSpec::Kind ParseReferenceKind(const std::string& name, const std::string& field);
void ValidateReference(const ReferenceSpec& r, const std::string& prefix);

/// eta_d(t) and its derivatives, with the spec's constant trigonometry done once.
class ReferenceGenerator {
 public:
  explicit ReferenceGenerator(const ReferenceSpec& spec);
  ReferenceSample At(double t) const;

 private:
  ReferenceSpec spec_;
  double cos_psi0_, sin_psi0_;
};

ReferenceSample EvalReference(const ReferenceSpec& r, double t);

}  // namespace vt
