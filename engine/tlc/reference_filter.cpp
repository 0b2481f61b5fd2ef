#include "reference_filter.h"

#include <algorithm>
#include <cmath>

namespace vt::tlc {

void ReferenceFilter::ResetFilter(const Vec3& eta0, const Vec3& deta0) {
  if (p_.kind == Kind::kNtd) ntd_.Reset(eta0, deta0, h_);
  if (p_.kind == Kind::kSold) sold_.Reset(eta0, deta0, h_);
}

void ReferenceFilter::StepFilter(const Vec3& eta_d) {
  if (p_.kind == Kind::kNtd) ntd_.Step(eta_d);
  if (p_.kind == Kind::kSold) sold_.Step(eta_d);
}

Vec3 ReferenceFilter::Position() const { return p_.kind == Kind::kNtd ? ntd_.position() : sold_.position(); }
Vec3 ReferenceFilter::Derivative() const { return p_.kind == Kind::kNtd ? ntd_.derivative() : sold_.derivative(); }
Vec3 ReferenceFilter::Acceleration() const {
  return p_.kind == Kind::kNtd ? ntd_.telemetry().acceleration : sold_.telemetry().acceleration;
}

double ReferenceFilter::MeasureRampLag() {
  // A slope well inside the NTD's linear zone (|fh| << r1) and settling times of
  // 40 filter time constants: the lag is then exact to rounding.
  const double slope = 1e-3 * p_.ntd.r1 * p_.ntd.h1;
  const double tau = p_.kind == Kind::kNtd ? std::max(p_.ntd.h1, h_) : p_.sold.t_m;
  const long steps = std::min<long>(200'000, static_cast<long>(std::ceil(40.0 * tau / h_)) + 10);
  ResetFilter(Vec3::Zero(), Vec3::Constant(slope));
  for (long k = 0; k < steps; ++k) StepFilter(Vec3::Constant(slope * static_cast<double>(k) * h_));
  // Position and derivative after the last Step belong to sample `steps`.
  const double t = static_cast<double>(steps) * h_;
  const double lag = (slope * t - Position()(0)) / Derivative()(0);
  return std::isfinite(lag) ? lag : 0.0;
}

void ReferenceFilter::Reset(const ReferenceSample& ref0, double h) {
  h_ = h;
  lag_ = 0.0;
  if (p_.kind == Kind::kBypass) return;
  if (p_.lag_compensation) lag_ = MeasureRampLag();
  ResetFilter(ref0.eta, Vec3::Zero());
}

ReferenceFilter::Output ReferenceFilter::Current(const ReferenceSample& ref) const {
  if (p_.kind == Kind::kBypass) return {ref.eta, ref.eta_dot};
  const Vec3 position = Position(), derivative = Derivative();
  if (!p_.lag_compensation) return {position, derivative};
  return {position + lag_ * derivative, derivative + lag_ * Acceleration()};
}

void ReferenceFilter::Step(const ReferenceSample& ref) {
  if (p_.kind != Kind::kBypass) StepFilter(ref.eta);
}

}  // namespace vt::tlc
