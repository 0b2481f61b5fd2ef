#pragma once
/// Nonlinear tracking differentiator (NTD), eq. (18), per axis:
///   fh            = fhan(eta_d*(k) - eta_d(k), deta_d*(k), r1, h1)
///   eta_d*(k+1)   = eta_d*(k) + h1 deta_d*(k)
///   deta_d*(k+1)  = deta_d*(k) + h1 fh
/// The text prints "h1 eta_d*(k)" in the position update; the derivative state
/// is meant (docs/model.md). The acceleration |fh| <= r1, so
/// from rest the derivative cannot peak beyond about sqrt(r1 |jump|), unlike
/// SOLD (17) whose derivative peaks at |jump| / (e T_m).
///
/// h1 apart from the controller sample h (an option beyond the paper): the NTD
/// takes n = ceil(h / h1) sub-steps of h / n per sample, fhan's filter factor
/// stays h1, and the reference is interpolated linearly from eta_d(k-1) to
/// eta_d(k) over the sub-steps (held, the deadbeat NTD would settle on each
/// stair within the sample and its derivative would drop to 0). The ramp delay
/// is then h + h1 (measured, tests/tlc/reference_filter_test.cpp) instead of 2 h. With h1 = h (the default) this is exactly
/// eq. (18), one step per sample on eta_d(k).
///
/// With n >= 2 and closed_form (the default) an axis whose sub-steps all stay
/// in fhan's linear zone is advanced by the closed form of NtdLinearMap (equal
/// to sub-stepping up to rounding, not bit for bit); the others are
/// sub-stepped. The sub-stepped axes of a sample run in one loop, interleaved
/// (their sub-steps are independent chains, so the CPU overlaps them), with
/// FhanKernel: bit for bit the per-axis loop of StepBySubsteps.
#include <vector>

#include "../types.h"
#include "fhan.h"
#include "ntd_linear_map.h"

namespace vt::tlc {

class Ntd {
 public:
  struct Params {
    double r1{20.0};   ///< acceleration factor (m/s^2 or rad/s^2): bound on |fh|
    double h1{0.01};   ///< NTD step and fhan filter factor (s)
    bool closed_form{true};  ///< n >= 2: linear-zone samples by NtdLinearMap (false: every sub-step)
  };
  struct Telemetry {
    Vec3 acceleration{Vec3::Zero()};  ///< mean d/dt deta_d* over the last sample
    int substeps{1};
    int closed_form_axes{0};  ///< axes the last sample advanced by the linear map
  };

  Ntd() = default;
  explicit Ntd(const Params& p) : p_(p) {}
  /// eta_d*(0) = eta0, deta_d*(0) = deta0; h is the controller sample (s).
  void Reset(const Vec3& eta0, const Vec3& deta0, double h);
  /// One controller sample: the states to k+1 with the reference eta_d(k).
  void Step(const Vec3& eta_d);
  /// Step by sub-stepping every axis, one after the other with Fhan: eq. (18)
  /// as written, the reference the closed form and the interleaved loop are
  /// checked against.
  void StepBySubsteps(const Vec3& eta_d);
  const Vec3& position() const { return x1_; }    ///< eta_d*(k)
  const Vec3& derivative() const { return x2_; }  ///< deta_d*(k)
  const Telemetry& telemetry() const { return tel_; }
  const Params& params() const { return p_; }

 private:
  void SubstepAxis(int i, const Vec3& eta_d);
  template <int kCount>
  void SubstepInterleaved(const int* axes, const Vec3& eta_d);
  void Finish(const Vec3& eta_d, const Vec3& x2_start);

  Params p_;
  Vec3 x1_{Vec3::Zero()};
  Vec3 x2_{Vec3::Zero()};
  Vec3 last_input_{Vec3::Zero()};  ///< eta_d(k-1), the start of the interpolation
  double hs_{0.01};  ///< sub-step length h / n
  double h_{0.01};
  Telemetry tel_;
  NtdLinearMap linear_map_;
  FhanKernel fhan_;
  std::vector<double> fractions_;  ///< s / n for s = 1..n, the interpolation's weights (computed at Reset)
};

}  // namespace vt::tlc
