#pragma once
/// How the best and the baseline fare across each ensemble of a job: the
/// spread of the objective's metric per axis and of the scenario cost, the
/// worst sample, and the same on a held-out ensemble (same vary, another seed)
/// that the search never saw, to show whether the gains generalise.
#include <array>
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "objective.h"

namespace vt {

/// min, median, 90th percentile (linear interpolation), max.
struct Spread {
  double min{0.0}, median{0.0}, p90{0.0}, max{0.0};
};
Spread SpreadOf(const std::vector<double>& values);

struct EnsembleDistribution {
  std::array<Spread, 3> axes;  ///< the objective's metric, per axis (x, y, psi)
  Spread cost;                 ///< the per-sample scenario cost
  int worst_index{0};          ///< the sample with the highest cost (the first of equals)
  double aggregate{0.0};       ///< the ensemble's aggregate of the costs
  bool diverged{false};        ///< some sample diverged
};

struct EnsembleReport {
  std::string base;
  int samples{0};
  std::uint64_t seed{0}, held_out_seed{0};
  std::string metric;
  EnsembleDistribution best, baseline;
  bool has_held_out{false};  ///< false when the job was cancelled first
  EnsembleDistribution held_out_best, held_out_baseline;
};

/// The distribution of these samples (one ensemble's, in sample order).
EnsembleDistribution Distribute(const ScenarioEnsemble& e, const std::string& metric,
                                const std::vector<ScenarioOutcome>& samples);

}  // namespace vt
