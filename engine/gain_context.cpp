#include "gain_context.h"

#include <algorithm>
#include <cmath>

#include "reference.h"

namespace vt {
namespace {

constexpr double kStudyLength = 1.255;  // CyberShip II (m)
constexpr double kStudyForce = 10.0;    // the study's |tau| limit (N, N m)

}  // namespace

const GainContext& StudyGainContext() {
  static const GainContext ctx{};
  return ctx;
}

GainContext GainContextFor(const Scenario& s) {
  GainContext ctx;
  ctx.model = ControllerModel(s);
  ctx.time_scale = ctx.model.length == kStudyLength ? 1.0 : std::sqrt(ctx.model.length / kStudyLength);
  for (int j = 0; j < 3; ++j) ctx.force_scale(j) = std::min(s.tau_max(j), -s.tau_min(j)) / kStudyForce;
  // Peak speed and acceleration of the reference over the horizon, from 2000 samples.
  const ReferenceGenerator ref(s.reference);
  double speed = 0.0, accel = 0.0;
  for (int k = 0; k <= 2000; ++k) {
    const ReferenceSample r = ref.At(s.T * k / 2000.0);
    speed = std::max(speed, r.eta_dot.head<2>().norm());
    accel = std::max(accel, r.eta_ddot.head<2>().norm());
  }
  ctx.ref_speed = speed;
  ctx.ref_accel = accel;
  ctx.h = s.h;
  return ctx;
}

}  // namespace vt
