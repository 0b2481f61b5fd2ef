#pragma once
/// Second-order linear differentiator (SOLD), eq. (17), per axis: the
/// alternative to the NTD that the paper replaces (its section III.B.1).
///   z1_dot = z2,   T_m z2_dot = -(z1 - eta_d) - 2 T_m z2     (as printed)
/// The printed form has the characteristic polynomial s^2 + 2 s + 1/T_m: its
/// damping ratio sqrt(T_m) falls and its decay rate stays 1/s as T_m -> 0. The
/// usual critically damped SOLD of the TLC literature,
///   T_m^2 z2_dot = -(z1 - eta_d) - 2 T_m z2      (poles at -1/T_m, double),
/// is the default (Form::kCriticallyDamped); docs/model.md explains the choice.
/// Both are discretised exactly (matrix exponential) for the reference held
/// over the sample h.
#include "../types.h"

namespace vt::tlc {

class Sold {
 public:
  enum class Form { kAsPrinted = 0, kCriticallyDamped = 1 };
  struct Params {
    double t_m{0.5};                      ///< time constant T_m (s)
    Form form{Form::kCriticallyDamped};
  };
  struct Telemetry {
    Vec3 acceleration{Vec3::Zero()};  ///< z2_dot over the last sample (mean)
  };

  Sold() = default;
  explicit Sold(const Params& p) : p_(p) {}
  void Reset(const Vec3& eta0, const Vec3& deta0, double h);
  void Step(const Vec3& eta_d);
  const Vec3& position() const { return z1_; }
  const Vec3& derivative() const { return z2_; }
  const Telemetry& telemetry() const { return tel_; }

 private:
  Params p_;
  Eigen::Matrix2d ad_{Eigen::Matrix2d::Identity()};  ///< e^{A h}
  Eigen::Vector2d bd_{Eigen::Vector2d::Zero()};      ///< int_0^h e^{A s} ds B
  Vec3 z1_{Vec3::Zero()};
  Vec3 z2_{Vec3::Zero()};
  double h_{0.01};
  Telemetry tel_;
};

}  // namespace vt::tlc
