#include "open_loop.h"

#include <algorithm>

#include "../config_error.h"

namespace vt {

ParamSchema OpenLoopController::Schema() {
  return {
      {"tau_u", 0.0, -1e4, 1e4, "N", "constant surge force (used when no table is given)", false},
      {"tau_v", 0.0, -1e4, 1e4, "N", "constant sway force (used when no table is given)", false},
      {"tau_r", 0.0, -1e4, 1e4, "N m", "constant yaw moment (used when no table is given)", false},
  };
}

void ValidateTauTable(const std::vector<TauSample>& table) {
  for (size_t i = 0; i < table.size(); ++i) {
    const std::string f = "tau_table[" + std::to_string(i) + "]";
    RequireFiniteInRange(f + ".t", table[i].t, -1e9, 1e9);
    for (int a = 0; a < 3; ++a) RequireFiniteInRange(f + ".tau[" + std::to_string(a) + "]", table[i].tau(a), -1e6, 1e6);
    if (i > 0 && !(table[i].t > table[i - 1].t)) throw ConfigError(f + ".t", "times must be strictly increasing");
  }
}

OpenLoopController::OpenLoopController(const ParamValues& params, std::vector<TauSample> table)
    : constant_(params.Get("tau_u"), params.Get("tau_v"), params.Get("tau_r")), table_(std::move(table)) {
  ValidateTauTable(table_);
}

void OpenLoopController::Reset(const ControllerContext& ctx) {
  telemetry_ = {};
  telemetry_.eta_d_filtered = ctx.ref0.eta;
}

Vec3 OpenLoopController::Output(const ControllerInput& in) {
  telemetry_.eta_d_filtered = in.ref.eta;
  if (table_.empty()) return constant_;
  if (in.t <= table_.front().t) return table_.front().tau;
  if (in.t >= table_.back().t) return table_.back().tau;
  const auto hi = std::upper_bound(table_.begin(), table_.end(), in.t,
                                   [](double t, const TauSample& s) { return t < s.t; });
  const auto lo = hi - 1;
  const double w = (in.t - lo->t) / (hi->t - lo->t);
  return (1.0 - w) * lo->tau + w * hi->tau;
}

}  // namespace vt
