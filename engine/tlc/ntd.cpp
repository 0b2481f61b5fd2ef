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
  // The same quotients the sub-step loop would divide out each time (a
  // division per sub-step competes with fhan's for the divider).
  fractions_.resize(static_cast<size_t>(tel_.substeps));
  for (int s = 1; s <= tel_.substeps; ++s) fractions_[static_cast<size_t>(s - 1)] = static_cast<double>(s) / tel_.substeps;
  fhan_ = FhanKernel(p_.r1, p_.h1);
  linear_map_.Configure(tel_.substeps, hs_, p_.h1, p_.r1 * p_.h1 * p_.h1);
}

void Ntd::SubstepAxis(int i, const Vec3& eta_d) {
  const int n = tel_.substeps;
  for (int s = 1; s <= n; ++s) {
    const double input = s == n ? eta_d(i) : last_input_(i) + (eta_d(i) - last_input_(i)) * (static_cast<double>(s) / n);
    const double fh = Fhan(x1_(i) - input, x2_(i), p_.r1, p_.h1);
    x1_(i) += hs_ * x2_(i);
    x2_(i) += hs_ * fh;
  }
}

template <int kCount>
void Ntd::SubstepInterleaved(const int* axes, const Vec3& eta_d) {
  // The same operations per axis as SubstepAxis, in the same order, so each
  // axis's result is the same bit for bit; only the axes take turns.
  double x1[kCount], x2[kCount], from[kCount], span[kCount], to[kCount];
  for (int j = 0; j < kCount; ++j) {
    const int i = axes[j];
    x1[j] = x1_(i);
    x2[j] = x2_(i);
    from[j] = last_input_(i);
    to[j] = eta_d(i);
    span[j] = eta_d(i) - last_input_(i);
  }
  const int n = tel_.substeps;
  const double hs = hs_;
  for (int s = 1; s <= n; ++s) {
    const double fraction = fractions_[static_cast<size_t>(s - 1)];
    for (int j = 0; j < kCount; ++j) {
      const double input = s == n ? to[j] : from[j] + span[j] * fraction;
      const double fh = fhan_(x1[j] - input, x2[j]);
      x1[j] += hs * x2[j];
      x2[j] += hs * fh;
    }
  }
  for (int j = 0; j < kCount; ++j) {
    x1_(axes[j]) = x1[j];
    x2_(axes[j]) = x2[j];
  }
}

void Ntd::Finish(const Vec3& eta_d, const Vec3& x2_start) {
  last_input_ = eta_d;
  tel_.acceleration = (x2_ - x2_start) / h_;
}

void Ntd::Step(const Vec3& eta_d) {
  const Vec3 x2_start = x2_;
  tel_.closed_form_axes = 0;
  int axes[3];
  int count = 0;
  for (int i = 0; i < 3; ++i) {
    if (p_.closed_form && linear_map_.valid() && linear_map_.Advance(x1_(i), x2_(i), last_input_(i), eta_d(i))) {
      ++tel_.closed_form_axes;
    } else {
      axes[count++] = i;
    }
  }
  if (count == 3) SubstepInterleaved<3>(axes, eta_d);
  if (count == 2) SubstepInterleaved<2>(axes, eta_d);
  if (count == 1) SubstepInterleaved<1>(axes, eta_d);
  Finish(eta_d, x2_start);
}

void Ntd::StepBySubsteps(const Vec3& eta_d) {
  const Vec3 x2_start = x2_;
  tel_.closed_form_axes = 0;
  for (int i = 0; i < 3; ++i) SubstepAxis(i, eta_d);
  Finish(eta_d, x2_start);
}

}  // namespace vt::tlc
