#include "ntd_linear_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vt::tlc {

void NtdLinearMap::Configure(int n, double hs, double h1, double d) {
  n_ = n;
  hs_ = hs;
  h1_ = h1;
  d_ = d;
  lambda_ = 1.0 - hs / h1;
  // hs = h / ceil(h / h1) <= h1 up to the rounding Ntd::Reset allows; a negative
  // lambda (hs a hair above h1) would oscillate, so it sub-steps instead.
  valid_ = n >= 2 && lambda_ >= 0.0 && d > 0.0;
  if (!valid_) return;
  lambda_n_ = std::pow(lambda_, n);
  n_lambda_n1_ = n * std::pow(lambda_, n - 1);
  lambda_last_ = std::pow(lambda_, n - 1);
  stationary_shift_ = lambda_ > 0.0 ? -1.0 / std::log(lambda_) : 0.0;
  step_ratio_ = hs / h1;
  powers_.clear();
  jordan_bound_ = std::numeric_limits<double>::infinity();
  if (n <= kMaxTable) {
    powers_.resize(static_cast<size_t>(n));
    for (int s = 0; s < n; ++s) powers_[static_cast<size_t>(s)] = std::pow(lambda_, s);
    double largest = 0.0;
    for (int s = 1; s < n; ++s) largest = std::max(largest, s * powers_[static_cast<size_t>(s - 1)]);
    jordan_bound_ = largest;
  }
}

double NtdLinearMap::Power(int s) const {
  return powers_.empty() ? std::pow(lambda_, s) : powers_[static_cast<size_t>(s)];
}

double NtdLinearMap::LargestA(double a0, double y0) const {
  // a(s) = lambda^s a0 + s lambda^(s-1) q over s = 0..n-1 (0^0 = 1).
  const double q = -step_ratio_ * y0;
  const auto at = [&](int s) {
    if (s == 0) return a0;
    return Power(s - 1) * (lambda_ * a0 + s * q);
  };
  double largest = std::max(std::abs(a0), std::abs(at(n_ - 1)));
  if (lambda_ == 0.0) return std::max(largest, std::abs(q));  // a(1) = q, a(s >= 2) = 0
  if (q != 0.0) {
    // d/ds [lambda^(s-1) (lambda a0 + s q)] = 0 at s* = -1 / ln(lambda) - lambda a0 / q.
    const double s_star = stationary_shift_ - lambda_ * a0 / q;
    if (s_star > 0.0 && s_star < n_ - 1) {
      const int below = static_cast<int>(s_star);
      largest = std::max({largest, std::abs(at(below)), std::abs(at(std::min(below + 1, n_ - 1)))});
    }
  }
  return largest;
}

}  // namespace vt::tlc
