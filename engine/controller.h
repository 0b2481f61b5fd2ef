#pragma once
/// The interface every controller implements (tlc, backstepping, adsmc, pid,
/// open_loop). The simulator drives it once per sample k:
///   1. tau_o = Output(in)        from the controller's states at k and the measurement
///   2. tau   = sat(tau_o)        by the actuator model (eq. (14)/(44))
///   3. Advance(in, tau)          every internal state updated to k+1
/// None sees the true disturbance: `in` carries only the measured state, the
/// reference and time.
#include <memory>
#include <string>
#include <vector>

#include "param_schema.h"
#include "reference.h"
#include "types.h"
#include "vessel.h"

namespace vt {

/// What a controller is told once, at Reset.
struct ControllerContext {
  VesselParams model;  ///< the nominal model the controller may use
  Vec3 tau_max;        ///< actuator limits (N, N, N m)
  Vec3 tau_min;
  double h{0.01};      ///< controller sample period (s)
  double t0{0.0};
  Vec3 eta0;           ///< measured initial pose
  Vec3 nu0;            ///< measured initial velocity
  ReferenceSample ref0;
};

/// One sample's measurement and reference.
struct ControllerInput {
  double t{0.0};
  Vec3 eta;
  Vec3 nu;
  ReferenceSample ref;
};

/// Internals the recorder reads each sample. Controllers without a block
/// leave its fields at their defaults (zero; filtered reference = reference).
struct ControllerTelemetry {
  Vec3 eta_d_filtered{Vec3::Zero()};  ///< eta_d* (the reference the loop tracks)
  Vec3 nu_command{Vec3::Zero()};      ///< nu* (velocity command)
  Vec3 disturbance_estimate{Vec3::Zero()};  ///< d_hat (acceleration level)
  Vec3 unmodeled_estimate{Vec3::Zero()};    ///< estimate of theta F1 (acceleration level)
  Vec3 zeta{Vec3::Zero()};            ///< auxiliary anti-saturation state
  double phi_hat{0.0};                ///< MLP NN weight-norm estimate
  Vec3 omega_hat{Vec3::Zero()};       ///< adaptive robust gain
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual void Reset(const ControllerContext& ctx) = 0;
  /// Commanded tau_o at sample k. Must not allocate.
  virtual Vec3 Output(const ControllerInput& in) = 0;
  /// States to k+1 given the applied (saturated) tau. Must not allocate.
  virtual void Advance(const ControllerInput& in, const Vec3& tau_applied) = 0;
  const ControllerTelemetry& Telemetry() const { return telemetry_; }

 protected:
  ControllerTelemetry telemetry_;
};

/// One table row of a scheduled input for `open_loop`.
struct TauSample {
  double t{0.0};
  Vec3 tau{Vec3::Zero()};
};

/// Everything a user can say about a controller.
struct ControllerConfig {
  std::string name;
  std::map<std::string, double> params;
  std::vector<TauSample> tau_table;  ///< open_loop only
};

}  // namespace vt
