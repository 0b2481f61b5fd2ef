#pragma once
/// `open_loop`: a given tau(t), for model validation. Either constant
/// (tau_u, tau_v, tau_r) or a table of (t, tau) rows linearly interpolated
/// and held beyond its ends. Feedback-free by design.
#include <vector>

#include "../controller.h"

namespace vt {

class OpenLoopController final : public Controller {
 public:
  static ParamSchema Schema();
  OpenLoopController(const ParamValues& params, std::vector<TauSample> table);
  void Reset(const ControllerContext& ctx) override;
  Vec3 Output(const ControllerInput& in) override;
  void Advance(const ControllerInput&, const Vec3&) override {}

 private:
  Vec3 constant_;
  std::vector<TauSample> table_;
};

/// Throws ConfigError("tau_table[i].t") unless times are finite and strictly increasing.
void ValidateTauTable(const std::vector<TauSample>& table);

}  // namespace vt
