#include "ntd.h"

#include <algorithm>
#include <cmath>

#include "fhan.h"

namespace vt::tlc {

void Ntd::Reset(const Vec3& eta0, const Vec3& deta0, double h) {
  x1_ = eta0;
  x2_ = deta0;
  last_input_ = eta0;
  h_ = h;
  // The 1e-9 keeps h1 = h (up to rounding) at exactly one step per sample.
  tel_ = {};
  tel_.substeps = std::max(1, static_cast<int>(std::ceil(h / p_.h1 - 1e-9)));
  hs_ = h / tel_.substeps;
}

void Ntd::Step(const Vec3& eta_d) {
  const Vec3 x2_start = x2_;
  const int n = tel_.substeps;
  for (int s = 1; s <= n; ++s) {
    const Vec3 input = s == n ? eta_d : Vec3(last_input_ + (eta_d - last_input_) * (static_cast<double>(s) / n));
    for (int i = 0; i < 3; ++i) {
      const double fh = Fhan(x1_(i) - input(i), x2_(i), p_.r1, p_.h1);
      x1_(i) += hs_ * x2_(i);
      x2_(i) += hs_ * fh;
    }
  }
  last_input_ = eta_d;
  tel_.acceleration = (x2_ - x2_start) / h_;
}

}  // namespace vt::tlc
