#pragma once
/// External disturbance b(t) (force level: N, N, N m) per axis: a constant, a
/// sum of harmonics, a first-order Gauss-Markov process and wave-frequency
/// loads drawn from a JONSWAP spectrum; plus an irrotational ocean current that
/// enters the plant through the relative velocity (docs/model.md). The paper's
/// eqs. (66)-(67) are presets of the harmonics. b(t) enters as M^-1 b(t).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "types.h"

namespace vt {

struct Harmonic {
  double omega{0.0};    ///< angular frequency (rad/s)
  double sin_amp{0.0};  ///< amplitude of sin(omega t)
  double cos_amp{0.0};  ///< amplitude of cos(omega t)
};

struct AxisSignal {
  double constant{0.0};
  std::vector<Harmonic> harmonics;
};

/// First-order Gauss-Markov process per axis, x' = -x / T_c + w: stationary,
/// zero mean, standard deviation sigma, correlation time T_c (slowly varying
/// current- or wind-like loads). Sampled exactly on knots T_c / 20 apart and
/// linear in between; the same seed gives the same series.
struct GaussMarkovSpec {
  Vec3 sigma{Vec3::Zero()};                     ///< standard deviation (N, N, N m); 0 = off
  Vec3 time_constant{Vec3::Constant(100.0)};    ///< correlation time T_c (s)
  std::uint64_t seed{1};
};

/// Wave-frequency loads: b_j(t) = gain_j sum_i a_i sin(w_i t + phi_ij), the
/// wave elevation of a JONSWAP spectrum S(w) (significant height hs, peak
/// period tp, peak enhancement gamma) on `components` equally spaced
/// frequencies over [0.5, 3] w_p, a_i = sqrt(2 S(w_i) dw), with seeded phases
/// phi_ij uniform in [0, 2 pi) and independent per axis.
struct WaveSpec {
  double hs{0.0};             ///< significant wave height H_s (m); 0 = off
  double tp{8.0};             ///< peak period T_p (s)
  double gamma{3.3};          ///< JONSWAP peak enhancement (1 = Pierson-Moskowitz)
  int components{30};         ///< number of sinusoids
  Vec3 gain{Vec3::Zero()};    ///< load per metre of elevation (N/m, N/m, N m/m)
  std::uint64_t seed{1};
};

/// Irrotational, constant ocean current in the earth frame (Fossen 2021, sec. 10.3).
struct CurrentSpec {
  double speed{0.0};      ///< V_c (m/s); 0 = off
  double direction{0.0};  ///< beta_c: the direction it flows towards, from the x axis (rad)
};

struct DisturbanceSpec {
  std::array<AxisSignal, 3> axes;  ///< surge (N), sway (N), yaw (N m)
  GaussMarkovSpec gauss_markov;
  WaveSpec waves;
  CurrentSpec current;
};

/// No disturbance at all.
DisturbanceSpec NoDisturbance();
/// The paper's eq. (66) scaled by `scale` (1 for case 1, 10 for case 2, eq. (67)).
DisturbanceSpec PaperDisturbance(double scale);

void ValidateDisturbance(const DisturbanceSpec& d, const std::string& prefix);

/// The constant and harmonics of b(t) (no Gauss-Markov or waves). Allocation-free.
Vec3 EvalDisturbance(const DisturbanceSpec& d, double t);

/// The JONSWAP spectrum S(w) (m^2 s) for H_s, T_p, gamma (DNV-RP-C205, eq. 3.5.5.4).
double Jonswap(double omega, double hs, double tp, double gamma);

}  // namespace vt

namespace vt {

/// b(t) at the three RK4 stage times of one step, t, t + h/2 and t + h.
struct StageDisturbance {
  Vec3 start, mid, end;
};

/// Evaluates a DisturbanceSpec fast and allocation-free: harmonics sharing a
/// frequency (across all axes) share one sincos, and the stage times t + h/2,
/// t + h follow from t by the angle-addition formulas with precomputed
/// sin/cos(omega h/2), sin/cos(omega h): exact up to rounding, re-anchored at
/// every step so nothing accumulates. Agrees with EvalDisturbance to ~1e-15.
/// Waves become harmonics; the Gauss-Markov knots over [0, horizon] are drawn
/// at construction (a counter-based generator: no global random state), so
/// Stages() and At() allocate nothing and depend on t only.
class DisturbanceGenerator {
 public:
  DisturbanceGenerator(const DisturbanceSpec& spec, double h, double horizon = 0.0);
  StageDisturbance Stages(double t) const;
  /// Stages(k h) for the steps k = 0, 1, 2, ... of a run, called in that order:
  /// sin/cos(omega t_k) of every harmonic is the last call's end stage
  /// (the rotation by omega h, no sincos), re-anchored by a direct sin/cos at
  /// every k that is a multiple of kReanchorSteps and at any k out of order, so
  /// the rounding of the rotations cannot accumulate beyond that many steps
  /// (the error against direct sin/cos is measured in
  /// tests/engine/disturbance_recurrence_test.cpp, docs/model.md).
  StageDisturbance StagesAtStep(long k);
  /// b(t) at any time.
  Vec3 At(double t) const;

  static constexpr long kReanchorSteps = 1024;

 private:
  Vec3 GaussMarkov(double t) const;
  struct Frequency;
  struct Phase {
    double s, c;  ///< sin and cos of omega t
  };
  /// Adds one frequency's terms at t, t + h/2, t + h to b from its phase at t;
  /// returns its phase at t + h.
  static Phase AddStages(const Frequency& f, Phase at, StageDisturbance& b);
  void AddGaussMarkov(double t, StageDisturbance& b) const;

  struct Frequency {
    double omega;
    double cos_half, sin_half, cos_full, sin_full;  ///< of omega h/2 and omega h
    Vec3 sin_amp{Vec3::Zero()}, cos_amp{Vec3::Zero()};
  };
  void AddHarmonic(int axis, double omega, double sin_amp, double cos_amp, double h);
  double step_;
  Vec3 constant_{Vec3::Zero()};
  std::vector<Frequency> frequencies_;
  std::vector<Phase> phases_;   ///< per frequency, at the step StagesAtStep expects next
  long next_step_{-1};
  std::array<double, 3> knot_step_{};                ///< Gauss-Markov knot spacing per axis (s)
  std::array<std::vector<double>, 3> knots_;         ///< Gauss-Markov values on the knots
};

}  // namespace vt
