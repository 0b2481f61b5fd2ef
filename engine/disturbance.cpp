#include "disturbance.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "config_error.h"

namespace vt {
namespace {

constexpr double kMaxLoad = 1e9;  // N or N m: a 6000 t supply vessel's thrusters reach 2e7 N m
constexpr size_t kMaxKnots = 2'000'000;

std::uint64_t SplitMix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// A counter-based uniform draw in (0, 1): the same (seed, stream, k) always
/// gives the same number, on any platform, with no generator state.
double Uniform(std::uint64_t seed, std::uint64_t stream, std::uint64_t k) {
  const std::uint64_t z = SplitMix64(SplitMix64(seed ^ SplitMix64(stream)) + k);
  return (static_cast<double>(z >> 11) + 0.5) * 0x1.0p-53;
}

/// A standard normal draw (Box-Muller on two counter-based uniforms).
double Normal(std::uint64_t seed, std::uint64_t stream, std::uint64_t k) {
  const double u1 = Uniform(seed, stream, 2 * k), u2 = Uniform(seed, stream, 2 * k + 1);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

void RequireVec(const std::string& field, const Vec3& v, double lo, double hi) {
  for (int i = 0; i < 3; ++i) RequireFiniteInRange(field + "[" + std::to_string(i) + "]", v(i), lo, hi);
}

}  // namespace

DisturbanceSpec NoDisturbance() { return {}; }

DisturbanceSpec PaperDisturbance(double scale) {
  DisturbanceSpec d;
  d.axes[0] = {0.5 * scale, {{0.2, 0.1 * scale, 0.0}, {0.1, 0.0, 0.3 * scale}}};
  d.axes[1] = {0.5 * scale, {{0.2, 0.2 * scale, 0.0}, {0.4, 0.0, 0.2 * scale}}};
  d.axes[2] = {0.5 * scale, {{0.1, 0.1 * scale, 0.0}, {0.2, 0.0, 0.1 * scale}}};
  return d;
}

void ValidateDisturbance(const DisturbanceSpec& d, const std::string& prefix) {
  for (int i = 0; i < 3; ++i) {
    const std::string axis = prefix + ".axes[" + std::to_string(i) + "]";
    RequireFiniteInRange(axis + ".constant", d.axes[i].constant, -kMaxLoad, kMaxLoad);
    if (d.axes[i].harmonics.size() > 64) throw ConfigError(axis + ".harmonics", "at most 64 harmonics per axis");
    for (size_t k = 0; k < d.axes[i].harmonics.size(); ++k) {
      const std::string h = axis + ".harmonics[" + std::to_string(k) + "]";
      RequireFiniteInRange(h + ".omega", d.axes[i].harmonics[k].omega, -1e4, 1e4);
      RequireFiniteInRange(h + ".sin_amp", d.axes[i].harmonics[k].sin_amp, -kMaxLoad, kMaxLoad);
      RequireFiniteInRange(h + ".cos_amp", d.axes[i].harmonics[k].cos_amp, -kMaxLoad, kMaxLoad);
    }
  }
  RequireVec(prefix + ".gauss_markov.sigma", d.gauss_markov.sigma, 0.0, kMaxLoad);
  RequireVec(prefix + ".gauss_markov.time_constant", d.gauss_markov.time_constant, 0.1, 1e7);
  const WaveSpec& w = d.waves;
  RequireFiniteInRange(prefix + ".waves.hs", w.hs, 0.0, 100.0);
  RequireFiniteInRange(prefix + ".waves.tp", w.tp, 0.1, 100.0);
  RequireFiniteInRange(prefix + ".waves.gamma", w.gamma, 1.0, 10.0);
  if (w.components < 1 || w.components > 1000) {
    throw ConfigError(prefix + ".waves.components", "must be an integer in [1, 1000]");
  }
  RequireVec(prefix + ".waves.gain", w.gain, -kMaxLoad, kMaxLoad);
  RequireFiniteInRange(prefix + ".current.speed", d.current.speed, 0.0, 100.0);
  RequireFiniteInRange(prefix + ".current.direction", d.current.direction, -1e3, 1e3);
}

double Jonswap(double omega, double hs, double tp, double gamma) {
  if (omega <= 0.0) return 0.0;
  const double wp = 2.0 * std::numbers::pi / tp;
  const double sigma = omega <= wp ? 0.07 : 0.09;
  const double x = wp / omega;
  const double pm = 5.0 / 16.0 * hs * hs * std::pow(wp, 4) * std::pow(omega, -5) * std::exp(-1.25 * std::pow(x, 4));
  const double peak = std::exp(-0.5 * std::pow((omega - wp) / (sigma * wp), 2));
  return (1.0 - 0.287 * std::log(gamma)) * pm * std::pow(gamma, peak);
}

Vec3 EvalDisturbance(const DisturbanceSpec& d, double t) {
  Vec3 b;
  for (int i = 0; i < 3; ++i) {
    double sum = d.axes[i].constant;
    for (const Harmonic& h : d.axes[i].harmonics) {
      const double a = h.omega * t;
      if (h.sin_amp != 0.0) sum += h.sin_amp * std::sin(a);
      if (h.cos_amp != 0.0) sum += h.cos_amp * std::cos(a);
    }
    b(i) = sum;
  }
  return b;
}

}  // namespace vt

namespace vt {

void DisturbanceGenerator::AddHarmonic(int axis, double omega, double sin_amp, double cos_amp, double h) {
  auto it = std::find_if(frequencies_.begin(), frequencies_.end(), [&](const Frequency& f) { return f.omega == omega; });
  if (it == frequencies_.end()) {
    frequencies_.push_back({omega, std::cos(0.5 * omega * h), std::sin(0.5 * omega * h), std::cos(omega * h),
                            std::sin(omega * h)});
    it = frequencies_.end() - 1;
  }
  it->sin_amp(axis) += sin_amp;
  it->cos_amp(axis) += cos_amp;
}

DisturbanceGenerator::DisturbanceGenerator(const DisturbanceSpec& spec, double h, double horizon)
    : step_(h) {
  for (int i = 0; i < 3; ++i) {
    constant_(i) = spec.axes[i].constant;
    for (const Harmonic& hm : spec.axes[i].harmonics) AddHarmonic(i, hm.omega, hm.sin_amp, hm.cos_amp, h);
  }
  const WaveSpec& w = spec.waves;
  if (w.hs > 0.0 && w.gain != Vec3::Zero()) {
    const double wp = 2.0 * std::numbers::pi / w.tp, lo = 0.5 * wp, dw = (3.0 * wp - lo) / w.components;
    for (int k = 0; k < w.components; ++k) {
      const double omega = lo + (k + 0.5) * dw;
      const double a = std::sqrt(2.0 * Jonswap(omega, w.hs, w.tp, w.gamma) * dw);
      for (int i = 0; i < 3; ++i) {
        if (w.gain(i) == 0.0) continue;
        // gain a sin(w t + phi) = gain a (cos(phi) sin(w t) + sin(phi) cos(w t))
        const double phi = 2.0 * std::numbers::pi * Uniform(w.seed, 3 + i, static_cast<std::uint64_t>(k));
        AddHarmonic(i, omega, w.gain(i) * a * std::cos(phi), w.gain(i) * a * std::sin(phi), h);
      }
    }
  }
  const GaussMarkovSpec& gm = spec.gauss_markov;
  for (int i = 0; i < 3; ++i) {
    if (gm.sigma(i) == 0.0) continue;
    const double span = std::max(horizon, 0.0) + 2.0 * h;
    double dt = gm.time_constant(i) / 20.0;
    if (span / dt > static_cast<double>(kMaxKnots)) dt = span / static_cast<double>(kMaxKnots);
    const size_t n = static_cast<size_t>(std::ceil(span / dt)) + 2;
    // Exact discretisation of x' = -x / T_c + w on the knots, started stationary.
    const double a = std::exp(-dt / gm.time_constant(i)), b = gm.sigma(i) * std::sqrt(1.0 - a * a);
    std::vector<double>& x = knots_[i];
    x.resize(n);
    x[0] = gm.sigma(i) * Normal(gm.seed, i, 0);
    for (size_t k = 1; k < n; ++k) x[k] = a * x[k - 1] + b * Normal(gm.seed, i, k);
    knot_step_[i] = dt;
  }
  phases_.resize(frequencies_.size());
}

Vec3 DisturbanceGenerator::GaussMarkov(double t) const {
  Vec3 g = Vec3::Zero();
  for (int i = 0; i < 3; ++i) {
    const std::vector<double>& x = knots_[i];
    if (x.empty()) continue;
    const double pos = std::clamp(t / knot_step_[i], 0.0, static_cast<double>(x.size() - 1));
    const size_t k = std::min(static_cast<size_t>(pos), x.size() - 2);
    g(i) = x[k] + (pos - static_cast<double>(k)) * (x[k + 1] - x[k]);
  }
  return g;
}

Vec3 DisturbanceGenerator::At(double t) const {
  Vec3 b = constant_;
  for (const Frequency& f : frequencies_) b += std::sin(f.omega * t) * f.sin_amp + std::cos(f.omega * t) * f.cos_amp;
  return b + GaussMarkov(t);
}

// Inlined: called once per frequency per step, the call would cost as much as the body.
[[gnu::always_inline]] inline DisturbanceGenerator::Phase DisturbanceGenerator::AddStages(const Frequency& f, Phase at, StageDisturbance& b) {
  const double s = at.s, c = at.c;
  const double s_mid = s * f.cos_half + c * f.sin_half, c_mid = c * f.cos_half - s * f.sin_half;
  const double s_end = s * f.cos_full + c * f.sin_full, c_end = c * f.cos_full - s * f.sin_full;
  b.start += s * f.sin_amp + c * f.cos_amp;
  b.mid += s_mid * f.sin_amp + c_mid * f.cos_amp;
  b.end += s_end * f.sin_amp + c_end * f.cos_amp;
  return {s_end, c_end};
}

void DisturbanceGenerator::AddGaussMarkov(double t, StageDisturbance& b) const {
  if (knot_step_[0] + knot_step_[1] + knot_step_[2] > 0.0) {
    b.start += GaussMarkov(t);
    b.mid += GaussMarkov(t + 0.5 * step_);
    b.end += GaussMarkov(t + step_);
  }
}

StageDisturbance DisturbanceGenerator::Stages(double t) const {
  StageDisturbance b{constant_, constant_, constant_};
  for (const Frequency& f : frequencies_) AddStages(f, {std::sin(f.omega * t), std::cos(f.omega * t)}, b);
  AddGaussMarkov(t, b);
  return b;
}

StageDisturbance DisturbanceGenerator::StagesAtStep(long k) {
  const double t = static_cast<double>(k) * step_;
  const bool anchor = k != next_step_ || k % kReanchorSteps == 0;
  StageDisturbance b{constant_, constant_, constant_};
  for (size_t i = 0; i < frequencies_.size(); ++i) {
    const Frequency& f = frequencies_[i];
    if (anchor) phases_[i] = {std::sin(f.omega * t), std::cos(f.omega * t)};
    phases_[i] = AddStages(f, phases_[i], b);
  }
  next_step_ = k + 1;
  AddGaussMarkov(t, b);
  return b;
}

}  // namespace vt
