#include "reference.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "angle.h"
#include "config_error.h"

namespace vt {
namespace {

constexpr size_t kMaxPoints = 100'000;

struct KindName {
  ReferenceSpec::Kind kind;
  const char* name;
};
constexpr KindName kKinds[] = {
    {ReferenceSpec::Kind::kCircle, "circle"},         {ReferenceSpec::Kind::kLine, "line"},
    {ReferenceSpec::Kind::kPoint, "point"},           {ReferenceSpec::Kind::kLemniscate, "lemniscate"},
    {ReferenceSpec::Kind::kWaypoints, "waypoints"},   {ReferenceSpec::Kind::kLawnmower, "lawnmower"},
    {ReferenceSpec::Kind::kTable, "table"},
};

/// Responses of the critically damped third-order model 1 / (tau s + 1)^3
/// started at time 0: r[0] to a unit ramp, r[1], r[2], r[3] its derivatives
/// (r[1] is also the unit-step response, so r[2], r[3] are the step's).
std::array<double, 4> ThirdOrderRamp(double t, double tau) {
  if (t <= 0.0) return {0.0, 0.0, 0.0, 0.0};
  const double s = t / tau;
  const double e = s > 50.0 ? 0.0 : std::exp(-s);  // e^-50 is below every term's rounding
  return {tau * (s - 3.0 + e * (3.0 + 2.0 * s + 0.5 * s * s)), 1.0 - e * (1.0 + s + 0.5 * s * s),
          e * s * s / (2.0 * tau), e * (2.0 * s - s * s) / (2.0 * tau * tau)};
}

/// Heading of a planar path from its first three derivatives: psi = atan2(y', x')
/// with psi', psi'' from the curvature formula.
void TangentHeading(double xd, double yd, double xdd, double ydd, double xddd, double yddd, double* psi_dot,
                    double* psi_ddot) {
  const double n = xd * ydd - yd * xdd, dn = xd * yddd - yd * xddd;
  const double q = xd * xd + yd * yd, dq = 2.0 * (xd * xdd + yd * ydd);
  *psi_dot = n / q;
  *psi_ddot = (dn * q - n * dq) / (q * q);
}

/// Natural cubic spline (zero second derivative at both ends) through (t_i, y_i).
std::vector<double> SplineSecondDerivatives(const std::vector<double>& t, const std::vector<double>& y) {
  const size_t n = t.size();
  std::vector<double> m(n, 0.0);
  if (n < 3) return m;
  // Thomas algorithm for the tridiagonal system of the interior second derivatives.
  std::vector<double> c(n, 0.0), d(n, 0.0);
  for (size_t i = 1; i + 1 < n; ++i) {
    const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
    const double rhs = 6.0 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
    const double diag = 2.0 * (h0 + h1) - h0 * c[i - 1];
    c[i] = h1 / diag;
    d[i] = (rhs - h0 * d[i - 1]) / diag;
  }
  for (size_t i = n - 2; i >= 1; --i) m[i] = d[i] - c[i] * m[i + 1];
  return m;
}

}  // namespace

const char* ReferenceKindName(ReferenceSpec::Kind kind) {
  for (const KindName& k : kKinds) {
    if (k.kind == kind) return k.name;
  }
  return "circle";
}

ReferenceSpec::Kind ParseReferenceKind(const std::string& name, const std::string& field) {
  std::string known;
  for (const KindName& k : kKinds) {
    if (name == k.name) return k.kind;
    known += (known.empty() ? "" : ", ") + std::string(k.name);
  }
  throw ConfigError(field, "unknown reference kind '" + name + "' (expected " + known + ")");
}

void ValidateReference(const ReferenceSpec& r, const std::string& prefix) {
  RequireFiniteInRange(prefix + ".radius", r.radius, 0.0, 1e6);
  RequireFiniteInRange(prefix + ".rate", r.rate, -10.0, 10.0);
  RequireFiniteInRange(prefix + ".x0", r.x0, -1e6, 1e6);
  RequireFiniteInRange(prefix + ".y0", r.y0, -1e6, 1e6);
  RequireFiniteInRange(prefix + ".psi0", r.psi0, -1e3, 1e3);
  RequireFiniteInRange(prefix + ".speed", r.speed, -1e3, 1e3);
  RequireFiniteInRange(prefix + ".smoothing", r.smoothing, 1e-3, 1e4);
  RequireFiniteInRange(prefix + ".leg_length", r.leg_length, 1e-3, 1e6);
  RequireFiniteInRange(prefix + ".spacing", r.spacing, -1e6, 1e6);
  if (r.legs < 1 || r.legs > 1000) throw ConfigError(prefix + ".legs", "must be an integer in [1, 1000]");
  using K = ReferenceSpec::Kind;
  if (r.kind == K::kLemniscate && (r.rate == 0.0 || r.radius <= 0.0)) {
    throw ConfigError(prefix + ".rate", "a lemniscate needs rate != 0 and radius > 0");
  }
  if ((r.kind == K::kWaypoints || r.kind == K::kLawnmower) && r.speed <= 0.0) {
    throw ConfigError(prefix + ".speed", "must be > 0 for a " + std::string(ReferenceKindName(r.kind)) + " path");
  }
  if (r.waypoints.size() > kMaxPoints) throw ConfigError(prefix + ".waypoints", "at most 100000 points");
  if (r.kind == K::kWaypoints && r.waypoints.empty()) {
    throw ConfigError(prefix + ".waypoints", "needs at least one point after the start (x0, y0)");
  }
  double px = r.x0, py = r.y0;
  for (size_t i = 0; i < r.waypoints.size(); ++i) {
    const std::string f = prefix + ".waypoints[" + std::to_string(i) + "]";
    RequireFiniteInRange(f + ".x", r.waypoints[i].x, -1e6, 1e6);
    RequireFiniteInRange(f + ".y", r.waypoints[i].y, -1e6, 1e6);
    if (r.waypoints[i].x == px && r.waypoints[i].y == py) throw ConfigError(f, "coincides with the previous point");
    px = r.waypoints[i].x;
    py = r.waypoints[i].y;
  }
  if (r.table.size() > kMaxPoints) throw ConfigError(prefix + ".table", "at most 100000 rows");
  if (r.kind == K::kTable && r.table.size() < 2) throw ConfigError(prefix + ".table", "needs at least two rows");
  for (size_t i = 0; i < r.table.size(); ++i) {
    const std::string f = prefix + ".table[" + std::to_string(i) + "]";
    const ReferenceRow& row = r.table[i];
    RequireFiniteInRange(f + ".t", row.t, -1e9, 1e9);
    RequireFiniteInRange(f + ".x", row.x, -1e6, 1e6);
    RequireFiniteInRange(f + ".y", row.y, -1e6, 1e6);
    RequireFiniteInRange(f + ".psi", row.psi, -1e6, 1e6);
    if (i > 0 && row.t <= r.table[i - 1].t) throw ConfigError(f + ".t", "times must increase strictly");
  }
}

std::vector<Waypoint> LawnmowerWaypoints(const ReferenceSpec& r) {
  const double c = std::cos(r.psi0), s = std::sin(r.psi0);
  std::vector<Waypoint> out;
  double x = r.x0, y = r.y0;
  for (int k = 0; k < r.legs; ++k) {
    const double dir = k % 2 == 0 ? 1.0 : -1.0;
    x += dir * r.leg_length * c;
    y += dir * r.leg_length * s;
    out.push_back({x, y});
    if (k + 1 < r.legs) {
      x -= r.spacing * s;  // to the left of the first leg
      y += r.spacing * c;
      out.push_back({x, y});
    }
  }
  return out;
}

ReferenceGenerator::ReferenceGenerator(const ReferenceSpec& spec)
    : spec_(spec), cos_psi0_(std::cos(spec.psi0)), sin_psi0_(std::sin(spec.psi0)) {
  using K = ReferenceSpec::Kind;
  if (spec.kind == K::kWaypoints || spec.kind == K::kLawnmower) {
    // The piecewise-linear schedule at constant speed: velocity and heading
    // change at each waypoint time. Legs' headings are unwrapped so that each
    // turn takes the short way round.
    const std::vector<Waypoint> points = spec.kind == K::kLawnmower ? LawnmowerWaypoints(spec) : spec.waypoints;
    double px = spec.x0, py = spec.y0, t = 0.0, vx = 0.0, vy = 0.0, psi = 0.0;
    for (size_t i = 0; i < points.size(); ++i) {
      const double dx = points[i].x - px, dy = points[i].y - py, len = std::hypot(dx, dy);
      const double nvx = spec.speed * dx / len, nvy = spec.speed * dy / len;
      const double leg_psi = std::atan2(dy, dx);
      const double npsi = i == 0 ? leg_psi : psi + WrapToPi(leg_psi - psi);
      if (i == 0) psi_start_ = npsi;
      breakpoints_.push_back({t, nvx - vx, nvy - vy, i == 0 ? 0.0 : npsi - psi});
      vx = nvx;
      vy = nvy;
      psi = npsi;
      t += len / spec.speed;
      px = points[i].x;
      py = points[i].y;
    }
    breakpoints_.push_back({t, -vx, -vy, 0.0});
  }
  if (spec.kind == K::kTable) {
    std::vector<double> t, ch[3];
    double psi = 0.0;
    for (size_t i = 0; i < spec.table.size(); ++i) {
      const ReferenceRow& row = spec.table[i];
      psi = i == 0 ? row.psi : psi + WrapToPi(row.psi - psi);
      t.push_back(row.t);
      ch[0].push_back(row.x);
      ch[1].push_back(row.y);
      ch[2].push_back(psi);
    }
    knots_ = t;
    table_first_ = Vec3(ch[0].front(), ch[1].front(), ch[2].front());
    table_last_ = Vec3(ch[0].back(), ch[1].back(), ch[2].back());
    cubics_.resize(t.size() - 1);
    for (int c = 0; c < 3; ++c) {
      const std::vector<double> m = SplineSecondDerivatives(t, ch[c]);
      for (size_t i = 0; i + 1 < t.size(); ++i) {
        const double h = t[i + 1] - t[i];
        cubics_[i][c] = {ch[c][i], (ch[c][i + 1] - ch[c][i]) / h - h * (2.0 * m[i] + m[i + 1]) / 6.0, 0.5 * m[i],
                         (m[i + 1] - m[i]) / (6.0 * h)};
      }
    }
  }
}

ReferenceSample ReferenceGenerator::Schedule(double t) const {
  ReferenceSample s;
  s.eta << spec_.x0, spec_.y0, psi_start_;
  s.eta_dot.setZero();
  s.eta_ddot.setZero();
  for (const Breakpoint& b : breakpoints_) {
    if (b.t >= t) break;
    const std::array<double, 4> r = ThirdOrderRamp(t - b.t, spec_.smoothing);
    s.eta += Vec3(b.dvx * r[0], b.dvy * r[0], b.dpsi * r[1]);
    s.eta_dot += Vec3(b.dvx * r[1], b.dvy * r[1], b.dpsi * r[2]);
    s.eta_ddot += Vec3(b.dvx * r[2], b.dvy * r[2], b.dpsi * r[3]);
  }
  return s;
}

ReferenceSample ReferenceGenerator::Table(double t) const {
  ReferenceSample s;
  s.eta_dot.setZero();
  s.eta_ddot.setZero();
  if (t < knots_.front() || t > knots_.back()) {
    s.eta = t < knots_.front() ? table_first_ : table_last_;  // held before the first and after the last row
    return s;
  }
  const size_t i = std::min(
      static_cast<size_t>(std::upper_bound(knots_.begin(), knots_.end(), t) - knots_.begin()) - 1, cubics_.size() - 1);
  const double x = t - knots_[i];
  for (int c = 0; c < 3; ++c) {
    const Cubic& q = cubics_[i][c];
    s.eta(c) = q.a + x * (q.b + x * (q.c + x * q.d));
    s.eta_dot(c) = q.b + x * (2.0 * q.c + 3.0 * x * q.d);
    s.eta_ddot(c) = 2.0 * q.c + 6.0 * x * q.d;
  }
  return s;
}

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
    case ReferenceSpec::Kind::kLemniscate: {
      // Lemniscate of Gerono in the frame rotated by psi0 about (x0, y0).
      const double a = r.radius, w = r.rate, th = w * t;
      const double s1 = std::sin(th), c1 = std::cos(th), s2 = std::sin(2.0 * th), c2 = std::cos(2.0 * th);
      const double x = a * s1, xd = a * w * c1, xdd = -a * w * w * s1, xddd = -a * w * w * w * c1;
      const double y = 0.5 * a * s2, yd = a * w * c2, ydd = -2.0 * a * w * w * s2, yddd = -4.0 * a * w * w * w * c2;
      // The tangent's angle, continuous: where x' changes sign both branches
      // give the same angle (x' = 0 implies y' = -a w).
      const double tangent = xd >= 0.0 ? std::atan2(yd, xd)
                                       : std::atan2(-yd, -xd) + (w > 0.0 ? -std::numbers::pi : std::numbers::pi);
      double psi_dot, psi_ddot;
      TangentHeading(xd, yd, xdd, ydd, xddd, yddd, &psi_dot, &psi_ddot);
      const double c = cos_psi0_, sn = sin_psi0_;
      s.eta << r.x0 + c * x - sn * y, r.y0 + sn * x + c * y, r.psi0 + tangent;
      s.eta_dot << c * xd - sn * yd, sn * xd + c * yd, psi_dot;
      s.eta_ddot << c * xdd - sn * ydd, sn * xdd + c * ydd, psi_ddot;
      break;
    }
    case ReferenceSpec::Kind::kWaypoints:
    case ReferenceSpec::Kind::kLawnmower:
      return Schedule(t);
    case ReferenceSpec::Kind::kTable:
      return Table(t);
  }
  return s;
}

ReferenceSample EvalReference(const ReferenceSpec& r, double t) { return ReferenceGenerator(r).At(t); }

}  // namespace vt
