// Scenario preview: the reference path and the true disturbance of a scenario
// before anything runs, for the dashboard's editor. It evaluates the reference
// and the disturbance only (no controller, no plant), at `points` times of the
// scenario's step grid, so its cost is bounded by `points` whatever the horizon
// (the disturbance generator's own set-up is bounded by its knot limit).
#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/config_error.h"
#include "engine/disturbance.h"
#include "engine/reference.h"
#include "engine/scenario.h"
#include "server/codec/run_request.h"
#include "server/http/request.h"
#include "server/http/routes/routes.h"

namespace vt {
namespace {

constexpr int kDefaultPoints = 2000;
constexpr int kMaxPoints = 10000;

int PointsFromJson(const json& body) {
  if (!body.contains("points") || body["points"].is_null()) return kDefaultPoints;
  const double v = NumberFromJson(body["points"], "points");
  if (v != std::floor(v) || v < 2 || v > kMaxPoints) {
    throw ConfigError("points", "must be an integer in [2, " + std::to_string(kMaxPoints) + "], got " + FormatNumber(v));
  }
  return static_cast<int>(v);
}

/// The step indices previewed: every step when there are at most `points`,
/// else `points` indices spread evenly from 0 to the last step (both included).
std::vector<long> SampleSteps(long steps, int points) {
  std::vector<long> k;
  if (steps + 1 <= points) {
    for (long i = 0; i <= steps; ++i) k.push_back(i);
    return k;
  }
  k.reserve(static_cast<size_t>(points));
  for (int i = 0; i < points; ++i) {
    k.push_back(static_cast<long>(std::llround(static_cast<double>(i) * static_cast<double>(steps) / (points - 1))));
  }
  return k;
}

json WaypointsJson(const ReferenceSpec& r) {
  json out = json::array();
  std::vector<Waypoint> points;
  if (r.kind == ReferenceSpec::Kind::kWaypoints) points = r.waypoints;
  if (r.kind == ReferenceSpec::Kind::kLawnmower) points = LawnmowerWaypoints(r);
  for (const Waypoint& w : points) out.push_back({w.x, w.y});
  return out;
}

}  // namespace

void HandleScenarioPreview(ApiContext& ctx, const Request& req, Response& res) {
  const json body = ParseJsonObjectBody(req);
  RequireKnownKeys(body, {"scenario", "overrides", "points"});
  const int points = PointsFromJson(body);
  // The same parsing and step budget as POST /api/runs: a scenario the preview
  // accepts is one a run accepts.
  const Scenario s = ScenarioFromRequest(body, ctx.scenarios, ctx.step_budget);
  const std::vector<long> steps = SampleSteps(StepCount(s), points);

  const ReferenceGenerator reference(s.reference);
  const DisturbanceGenerator disturbance(s.disturbance, s.h, s.T);
  const CurrentSpec& current = s.disturbance.current;
  const double cx = current.speed * std::cos(current.direction), cy = current.speed * std::sin(current.direction);

  const size_t n = steps.size();
  std::vector<double> t(n), xd(n), yd(n), psid(n), b1(n), b2(n), b3(n), uc(n), vc(n);
  for (size_t i = 0; i < n; ++i) {
    t[i] = static_cast<double>(steps[i]) * s.h;
    const ReferenceSample r = reference.At(t[i]);
    const Vec3 b = disturbance.At(t[i]);
    xd[i] = r.eta(0);
    yd[i] = r.eta(1);
    psid[i] = r.eta(2);
    b1[i] = b(0);
    b2[i] = b(1);
    b3[i] = b(2);
    // The current in the body frame of a vessel on the reference (heading psi_d).
    const double c = std::cos(r.eta(2)), sn = std::sin(r.eta(2));
    uc[i] = c * cx + sn * cy;
    vc[i] = -sn * cx + c * cy;
  }

  json current_json = nullptr;
  if (current.speed != 0.0) {
    current_json = {{"speed", current.speed}, {"direction", current.direction}, {"vx", cx}, {"vy", cy},
                    {"u_c", uc}, {"v_c", vc}};
  }
  SendJson(res, {
                    {"name", s.name},
                    {"T", s.T},
                    {"h", s.h},
                    {"points", n},
                    {"t", t},
                    {"reference", {{"kind", ReferenceKindName(s.reference.kind)}, {"x_d", xd}, {"y_d", yd},
                                   {"psi_d", psid}, {"waypoints", WaypointsJson(s.reference)}}},
                    {"disturbance", {{"b1", b1}, {"b2", b2}, {"b3", b3}, {"current", current_json}}},
                });
}

}  // namespace vt
