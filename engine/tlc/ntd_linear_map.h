#pragma once
/// The NTD's n sub-steps of one sample as one linear map, valid while every
/// sub-step stays inside fhan's linear zone (|y| < d and |a| < d, d = r1 h1^2),
/// where fhan = -(e + 2 h1 x2) / h1^2 with e = x1 - input. One sub-step of
/// length hs = h / n is then, per axis,
///   [x1; x2](s+1) = A [x1; x2](s) + [0; c] u(s+1),
///   A = [1, hs; -c, 1 - 2 hs/h1],   c = hs / h1^2,
/// with the input u interpolated linearly over the sample (step delta per
/// sub-step). A has the double eigenvalue lambda = 1 - hs/h1, so with
/// N = A - lambda I (N^2 = 0): A^s = lambda^s I + s lambda^(s-1) N.
/// In the coordinates of the ramp's steady state, e~ = x1 - u(s+1) + 2 h1 delta/hs
/// and v = x2 - delta/hs, the sub-steps are the free response of A, so
///   y(s) = lambda^s y0 - h1 delta/hs                (c_y = [1, h1] is a left null vector of N)
///   a(s) = lambda^s a0 - s lambda^(s-1) (hs/h1) y0  (y0 = e~ + h1 v, a0 = e~ + 2 h1 v)
/// Both are unimodal in s, so their largest magnitude over s = 0..n-1 is at an
/// end or next to the one stationary point: the zone is checked exactly in O(1).
/// The result equals sub-stepping up to rounding (not bit for bit: the
/// operations differ); tests/tlc/ntd_linear_map_test.cpp states the tolerance.
/// The powers lambda^s the zone test needs are tabulated at Configure (for
/// n <= kMaxTable; std::pow beyond), the same values std::pow gives.
/// Before the exact test of |a|, a bound |a0| + M |q| >= |a(s)| (M the largest
/// s lambda^(s-1), q the Jordan term's factor) accepts the sample without the
/// stationary point's division and powers when it is below d by more than the
/// rounding of the exact test: the decision is the exact test's, cheaper.
#include <algorithm>
#include <cmath>
#include <vector>

namespace vt::tlc {

class NtdLinearMap {
 public:
  /// n >= 2 sub-steps of hs each, fhan filter factor h1, zone half-width d.
  /// valid() is false where the closed form does not hold (lambda < 0).
  void Configure(int n, double hs, double h1, double d);
  bool valid() const { return valid_; }
  /// Advances (x1, x2) over one sample with the input ramping from `from` to
  /// `to`, if every sub-step stays in the linear zone; otherwise returns false
  /// and leaves (x1, x2) unchanged.
  bool Advance(double& x1, double& x2, double from, double to) const;

  /// max |a(s)| over s = 0..n-1 as the sub-steps would round it (the exact test).
  double LargestA(double a0, double y0) const;
  /// LargestA(a0, y0) < d, decided first by the bound where it suffices.
  bool AInZone(double a0, double y0) const;

 private:
  static constexpr int kMaxTable = 1 << 16;
  double Power(int s) const;  ///< lambda^s, 0 <= s < n

  bool valid_{false};
  int n_{0};
  double hs_{0.0}, h1_{0.0}, d_{0.0};
  double lambda_{0.0};
  double lambda_n_{0.0}, n_lambda_n1_{0.0};  ///< lambda^n and n lambda^(n-1)
  double lambda_last_{0.0};                  ///< lambda^(n-1)
  double stationary_shift_{0.0};             ///< -1 / ln(lambda)
  double step_ratio_{0.0};                   ///< hs / h1
  double jordan_bound_{0.0};                 ///< >= max s lambda^(s-1) as tabulated (inf without a table)
  std::vector<double> powers_;               ///< lambda^s for s = 0..n-1 (n <= kMaxTable)
};

// Inline: Ntd::Step runs these for three axes a sample, and inlined the CPU
// overlaps their chains of divisions; the exact LargestA stays out of line.
inline bool NtdLinearMap::AInZone(double a0, double y0) const {
  // at(s) = lambda^(s-1) (lambda a0 + s q) rounds three times, so it is at
  // most (|a0| + M |q|)(1 + 3 eps) with lambda^(s-1) lambda <= 1; the sum
  // below rounds twice more. 1e-12 covers these relative errors with room.
  const double q = -step_ratio_ * y0;
  const double bound = std::abs(a0) + jordan_bound_ * std::abs(q);
  if (bound * (1.0 + 1e-12) < d_) return true;
  return LargestA(a0, y0) < d_;
}

inline bool NtdLinearMap::Advance(double& x1, double& x2, double from, double to) const {
  const double delta = (to - from) / n_;
  const double ramp_speed = delta / hs_;
  // Deviations from the ramp's steady state at the first sub-step.
  const double e = x1 - (from + delta) + 2.0 * h1_ * ramp_speed;
  const double v = x2 - ramp_speed;
  const double y0 = e + h1_ * v, a0 = e + 2.0 * h1_ * v;
  const double y_offset = -h1_ * ramp_speed;
  const double largest_y = std::max(std::abs(y0 + y_offset), std::abs(lambda_last_ * y0 + y_offset));
  if (!(largest_y < d_) || !AInZone(a0, y0)) return false;
  // [e~; v](n) = lambda^n [e~; v] + n lambda^(n-1) N [e~; v], N [e~; v] = (hs/h1) y0 [1; -1/h1].
  const double jordan = n_lambda_n1_ * step_ratio_ * y0;
  const double e_n = lambda_n_ * e + jordan;
  const double v_n = lambda_n_ * v - jordan / h1_;
  // e~(n) refers to the input of a sub-step n+1, to + delta.
  x1 = e_n - 2.0 * h1_ * ramp_speed + to + delta;
  x2 = v_n + ramp_speed;
  return true;
}

}  // namespace vt::tlc
