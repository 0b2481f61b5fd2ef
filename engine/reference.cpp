#include "reference.h"

#include <cmath>

#include "config_error.h"

namespace vt {

const char* ReferenceKindName(ReferenceSpec::Kind kind) {
  switch (kind) {
    case ReferenceSpec::Kind::kCircle: return "circle";
    case ReferenceSpec::Kind::kLine: return "line";
    case ReferenceSpec::Kind::kPoint: return "point";
  }
  return "circle";
}

ReferenceSpec::Kind ParseReferenceKind(const std::string& name, const std::string& field) {
  if (name == "circle") return ReferenceSpec::Kind::kCircle;
  if (name == "line") return ReferenceSpec::Kind::kLine;
  if (name == "point") return ReferenceSpec::Kind::kPoint;
  throw ConfigError(field, "unknown reference kind '" + name + "' (expected circle, line or point)");
}

void ValidateReference(const ReferenceSpec& r, const std::string& prefix) {
  RequireFiniteInRange(prefix + ".radius", r.radius, 0.0, 1e6);
  RequireFiniteInRange(prefix + ".rate", r.rate, -10.0, 10.0);
  RequireFiniteInRange(prefix + ".x0", r.x0, -1e6, 1e6);
  RequireFiniteInRange(prefix + ".y0", r.y0, -1e6, 1e6);
  RequireFiniteInRange(prefix + ".psi0", r.psi0, -1e3, 1e3);
  RequireFiniteInRange(prefix + ".speed", r.speed, -1e3, 1e3);
}

ReferenceGenerator::ReferenceGenerator(const ReferenceSpec& spec)
    : spec_(spec), cos_psi0_(std::cos(spec.psi0)), sin_psi0_(std::sin(spec.psi0)) {}

ReferenceSample ReferenceGenerator::At(double t) const {
  const ReferenceSpec& r = spec_;
  ReferenceSample s;
  switch (r.kind) {
    case ReferenceSpec::Kind::kCircle: {
      const double w = r.rate, a = r.psi0 + w * t;
      const double c = std::cos(a), sn = std::sin(a);
      // Rotated by psi0 about the start point; psi0 = 0 gives the paper's circle.
      s.eta << r.x0 + r.radius * (sn - sin_psi0_), r.y0 + r.radius * (cos_psi0_ - c), a;
      s.eta_dot << r.radius * w * c, r.radius * w * sn, w;
      s.eta_ddot << -r.radius * w * w * sn, r.radius * w * w * c, 0.0;
      break;
    }
    case ReferenceSpec::Kind::kLine:
      s.eta << r.x0 + r.speed * cos_psi0_ * t, r.y0 + r.speed * sin_psi0_ * t, r.psi0;
      s.eta_dot << r.speed * cos_psi0_, r.speed * sin_psi0_, 0.0;
      s.eta_ddot.setZero();
      break;
    case ReferenceSpec::Kind::kPoint:
      s.eta << r.x0, r.y0, r.psi0;
      s.eta_dot.setZero();
      s.eta_ddot.setZero();
      break;
  }
  return s;
}

ReferenceSample EvalReference(const ReferenceSpec& r, double t) { return ReferenceGenerator(r).At(t); }

}  // namespace vt
