#pragma once
/// The command filter at the head of Fig. 3: produces the reference the
/// kinematic loop tracks, eta_d*, and its derivative deta_d*, from eta_d.
///   kNtd    : the paper's NTD, eq. (18) (default)
///   kSold   : the linear differentiator of eq. (17) that the NTD replaces
///   kBypass : beyond the paper: eta_d and its analytic derivative pass through
///             (no filter, no lag) — for references known in closed form.
/// Lag compensation (beyond the paper, off by default): in their linear range
/// both filters follow a ramp with a constant delay L (for the NTD with
/// h1 = h exactly two samples, because eta_d*(k+2) = eta_d(k)). L is measured at
/// Reset by running the configured filter on a ramp, and the outputs are
/// advanced by it: eta_d* + L deta_d*, deta_d* + L dd eta_d*.
/// Sample order: Current() gives the outputs from the states at k; Step() takes
/// the filter to k+1 with eta_d(k).
#include "../reference.h"
#include "ntd.h"
#include "sold.h"

namespace vt::tlc {

class ReferenceFilter {
 public:
  enum class Kind { kSold = 0, kNtd = 1, kBypass = 2 };
  struct Params {
    Kind kind{Kind::kNtd};
    Ntd::Params ntd;
    Sold::Params sold;
    bool lag_compensation{false};
  };
  struct Output {
    Vec3 eta{Vec3::Zero()};      ///< eta_d*
    Vec3 eta_dot{Vec3::Zero()};  ///< deta_d*
  };

  ReferenceFilter() = default;
  explicit ReferenceFilter(const Params& p) : p_(p), ntd_(p.ntd), sold_(p.sold) {}
  /// Initial state eta_d*(0) = eta_d(0), deta_d*(0) = 0 (the study's set-up, docs/reproduction.md).
  void Reset(const ReferenceSample& ref0, double h);
  Output Current(const ReferenceSample& ref) const;
  void Step(const ReferenceSample& ref);
  /// The measured ramp delay L (s) of the configured filter (0 for kBypass).
  double lag() const { return lag_; }

 private:
  void ResetFilter(const Vec3& eta0, const Vec3& deta0);
  void StepFilter(const Vec3& eta_d);
  Vec3 Position() const;
  Vec3 Derivative() const;
  Vec3 Acceleration() const;
  double MeasureRampLag();

  Params p_;
  Ntd ntd_;
  Sold sold_;
  double h_{0.01};
  double lag_{0.0};
};

}  // namespace vt::tlc
