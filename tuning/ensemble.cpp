#include "ensemble.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/config_error.h"
#include "portable_random.h"

namespace vt {
namespace {

double Draw(const Distribution& d, double x, PortableRandom& r) {
  switch (d.kind) {
    case DistributionKind::kRelUniform:
      return x * (1.0 + r.Uniform(-d.a, d.a));
    case DistributionKind::kRelNormal:
      return x * (1.0 + d.a * r.Normal());
    case DistributionKind::kAddUniform:
      return x + r.Uniform(-d.a, d.a);
    case DistributionKind::kNormal:
      return x + d.a * r.Normal();
    case DistributionKind::kUniform:
      return r.Uniform(d.a, d.b);
  }
  return x;
}

double* VesselCoefficient(VesselParams& v, const std::string& name) {
  static const std::pair<const char*, double VesselParams::*> coefficients[] = {
      {"m11", &VesselParams::m11}, {"m22", &VesselParams::m22}, {"m33", &VesselParams::m33},
      {"d11", &VesselParams::d11}, {"d22", &VesselParams::d22}, {"d23", &VesselParams::d23},
      {"d32", &VesselParams::d32}, {"d33", &VesselParams::d33}};
  for (const auto& [n, member] : coefficients) {
    if (name == n) return &(v.*member);
  }
  return nullptr;
}

void DrawVec(Vec3& v, const Distribution& d, PortableRandom& r) {
  for (int i = 0; i < 3; ++i) v[i] = Draw(d, v[i], r);
}

void Apply(Scenario& s, const std::string& key, const Distribution& d, PortableRandom& r) {
  if (key.rfind("vessel.", 0) == 0) {
    double* c = VesselCoefficient(s.vessel, key.substr(7));
    *c = Draw(d, *c, r);
  } else if (key == "theta") {
    DrawVec(s.theta, d, r);
  } else if (key == "eta0") {
    DrawVec(s.eta0, d, r);
  } else if (key == "nu0") {
    DrawVec(s.nu0, d, r);
  } else if (key == "tau_max") {
    DrawVec(s.tau_max, d, r);
  } else if (key == "tau_min") {
    DrawVec(s.tau_min, d, r);
  } else if (key == "tau_limits") {
    for (int i = 0; i < 3; ++i) {
      const double scale = Draw(d, 1.0, r);
      s.tau_max[i] *= scale;
      s.tau_min[i] *= scale;
    }
  } else if (key == "disturbance.constant") {
    for (AxisSignal& a : s.disturbance.axes) a.constant = Draw(d, a.constant, r);
  } else if (key == "disturbance.amplitude") {
    for (AxisSignal& a : s.disturbance.axes) {
      for (Harmonic& h : a.harmonics) {
        const double scale = Draw(d, 1.0, r);
        h.sin_amp *= scale;
        h.cos_amp *= scale;
      }
    }
  } else if (key == "disturbance.phase") {
    // sin_amp sin(wt) + cos_amp cos(wt) = A sin(wt + phi): shift phi, keep A.
    for (AxisSignal& a : s.disturbance.axes) {
      for (Harmonic& h : a.harmonics) {
        const double amp = std::hypot(h.sin_amp, h.cos_amp);
        const double phase = Draw(d, std::atan2(h.cos_amp, h.sin_amp), r);
        h.sin_amp = amp * std::cos(phase);
        h.cos_amp = amp * std::sin(phase);
      }
    }
  }
}

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

}  // namespace

const std::vector<std::string>& EnsembleVaryKeys() {
  static const std::vector<std::string> keys = {
      "vessel.m11", "vessel.m22", "vessel.m33",    "vessel.d11", "vessel.d22",          "vessel.d23",
      "vessel.d32", "vessel.d33", "theta",         "eta0",       "nu0",                 "tau_max",
      "tau_min",    "tau_limits", "disturbance.amplitude",       "disturbance.phase", "disturbance.constant"};
  return keys;
}

void ValidateEnsemble(const ScenarioEnsemble& e) {
  if (e.samples < 1 || e.samples > kMaxEnsembleSamples) {
    throw ConfigError("samples", "must be an integer in [1, " + std::to_string(kMaxEnsembleSamples) + "], got " +
                                     std::to_string(e.samples));
  }
  const auto& keys = EnsembleVaryKeys();
  for (const auto& [key, d] : e.vary) {
    const std::string field = "vary." + key;
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
      std::string known;
      for (const std::string& k : keys) known += (known.empty() ? "" : ", ") + k;
      throw ConfigError(field, "unknown quantity (known: " + known + ")");
    }
    if (d.kind == DistributionKind::kUniform) {
      RequireFiniteInRange(field + ".uniform[0]", d.a, -1e6, 1e6);
      RequireFiniteInRange(field + ".uniform[1]", d.b, d.a, 1e6);
    } else if (d.kind == DistributionKind::kRelUniform || d.kind == DistributionKind::kRelNormal) {
      RequireFiniteInRange(field, d.a, 0.0, 1.0);
    } else {
      RequireFiniteInRange(field, d.a, 0.0, 1e6);
    }
  }
  RequireFiniteInRange("alpha", e.alpha, 1e-6, 1.0);
  RequireFiniteInRange("q", e.q, 0.0, 1.0);
  // Every sample must be runnable; the extremes of a bounded draw are not
  // enumerable, so each drawn sample is checked (cheap next to simulating it).
  for (int i = 0; i < e.samples; ++i) {
    try {
      ValidateScenario(DrawSample(e, i));
    } catch (const ConfigError& err) {
      throw ConfigError("vary", "sample " + std::to_string(i) + " is not runnable: " + err.field() + ": " +
                                    err.message());
    }
  }
}

std::uint64_t SampleSeed(std::uint64_t seed, std::uint64_t index) { return SplitMix64(SplitMix64(seed) ^ index); }

Scenario DrawSample(const ScenarioEnsemble& e, int index) {
  Scenario s = e.base;
  // A perturbed vessel is the plant: the controller keeps the base's model,
  // so the ensemble tests model error rather than moving the model with it.
  if (!s.controller_vessel) s.controller_vessel = e.base.vessel;
  PortableRandom r(SampleSeed(e.seed, static_cast<std::uint64_t>(index)));
  for (const auto& [key, d] : e.vary) Apply(s, key, d, r);
  s.name = e.base.name + "#" + std::to_string(index);
  return s;
}

std::vector<Scenario> DrawEnsemble(const ScenarioEnsemble& e) {
  std::vector<Scenario> out;
  out.reserve(e.samples);
  for (int i = 0; i < e.samples; ++i) out.push_back(DrawSample(e, i));
  return out;
}

ScenarioEnsemble HeldOut(const ScenarioEnsemble& e) {
  ScenarioEnsemble h = e;
  h.seed = e.held_out_seed != 0 ? e.held_out_seed : e.seed + 1;
  return h;
}

double Quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  const double h = static_cast<double>(values.size() - 1) * q;
  const size_t lo = static_cast<size_t>(std::floor(h));
  const size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (h - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

double AggregateCosts(const ScenarioEnsemble& e, std::vector<double> costs) {
  switch (e.aggregate) {
    case EnsembleAggregate::kMean:
      return std::accumulate(costs.begin(), costs.end(), 0.0) / static_cast<double>(costs.size());
    case EnsembleAggregate::kMax:
      return *std::max_element(costs.begin(), costs.end());
    case EnsembleAggregate::kCvar: {
      const size_t k = std::max<size_t>(1, static_cast<size_t>(std::ceil(e.alpha * static_cast<double>(costs.size()) - 1e-9)));
      std::sort(costs.begin(), costs.end(), std::greater<>());
      return std::accumulate(costs.begin(), costs.begin() + k, 0.0) / static_cast<double>(k);
    }
    case EnsembleAggregate::kQuantile:
      return Quantile(std::move(costs), e.q);
  }
  return 0.0;
}

}  // namespace vt
