#pragma once
/// A scenario ensemble: `samples` scenarios drawn from a base scenario, each
/// quantity of `vary` perturbed by its stated distribution. Sample i is drawn
/// by its own generator, PortableRandom(SampleSeed(seed, i)), in a fixed order
/// (vary keys in lexicographic order, then components x, y, psi, then the
/// harmonics in order), so a sample depends only on (base, vary, seed, i): the
/// same on every machine and thread count, and reproducible alone.
///
/// The vessel keys perturb the plant; the controller keeps the base's model
/// (controller_vessel, or the base vessel when it has none).
/// Keys: vessel.m11 ... vessel.d33, theta, eta0, nu0, tau_max, tau_min,
/// tau_limits (one draw scales both limits of an axis), disturbance.amplitude
/// (each harmonic's amplitude), disturbance.phase (each harmonic's phase, rad),
/// disturbance.constant (the constant force per axis: current or offset).
/// Distributions (x the base value, U uniform, N standard normal):
///   rel_uniform a: x (1 + U(-a, a))    rel_normal s: x (1 + s N)
///   add_uniform a: x + U(-a, a)        normal s:     x + s N
///   uniform [lo, hi]: U(lo, hi)
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "engine/scenario.h"

namespace vt {

enum class DistributionKind { kRelUniform, kRelNormal, kAddUniform, kNormal, kUniform };

struct Distribution {
  DistributionKind kind{DistributionKind::kRelUniform};
  double a{0.0};  ///< half-width, sd, or the lower bound of `uniform`
  double b{0.0};  ///< the upper bound of `uniform`
};

/// How an ensemble's sample costs combine into one value (c sorted ascending, n samples):
/// mean; max; cvar: the mean of the worst ceil(alpha n); quantile: linear
/// interpolation at h = (n - 1) q, c[floor h] + (h - floor h)(c[floor h + 1] - c[floor h]).
enum class EnsembleAggregate { kMean, kMax, kCvar, kQuantile };

struct ScenarioEnsemble {
  Scenario base;
  int samples{16};
  std::uint64_t seed{1};
  std::map<std::string, Distribution> vary;
  EnsembleAggregate aggregate{EnsembleAggregate::kMean};
  double alpha{0.1};  ///< cvar
  double q{0.9};      ///< quantile
  std::uint64_t held_out_seed{0};  ///< 0: seed + 1
};

inline constexpr int kMaxEnsembleSamples = 4096;

const std::vector<std::string>& EnsembleVaryKeys();

/// Throws ConfigError naming the field (relative to the ensemble: "vary.theta", "samples").
void ValidateEnsemble(const ScenarioEnsemble& e);
std::uint64_t SampleSeed(std::uint64_t seed, std::uint64_t index);
/// Sample `index` (0-based), named "<base>#<index>".
Scenario DrawSample(const ScenarioEnsemble& e, int index);
std::vector<Scenario> DrawEnsemble(const ScenarioEnsemble& e);
/// The same ensemble with its held-out seed.
ScenarioEnsemble HeldOut(const ScenarioEnsemble& e);

/// The aggregate of these costs (not empty).
double AggregateCosts(const ScenarioEnsemble& e, std::vector<double> costs);
/// The linear-interpolation quantile of unsorted values (not empty), q in [0, 1].
double Quantile(std::vector<double> values, double q);

}  // namespace vt
