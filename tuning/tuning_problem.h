#pragma once
/// What the optimiser needs from a checked tuning spec: the space it searches
/// and the settings of the search.
#include <cstddef>

#include "search_space.h"
#include "tuning_spec.h"

namespace vt {

/// The share of an `auto` (or refined global) budget spent globally.
inline constexpr double kGlobalShare = 0.7;
/// A penalised algorithm sees objective x (1 + kConstraintPenalty x violation).
inline constexpr double kConstraintPenalty = 10.0;

struct TuningProblem {
  SearchSpace space{};
  Algorithm algorithm{Algorithm::kAuto};
  bool local_refine{true};
  long max_evals{200};
  double max_seconds{0.0};
  unsigned seed{1};
  KeepRuns keep_runs{KeepRuns::kBest};
  ParamMap fixed{};      ///< reported with the best parameters
  size_t objectives{0};  ///< a multi-objective job's number of terms, else 0
  int threads{1};        ///< how many simulations run at once (sizes pagmo's batches)
  int local_starts{1};   ///< a refinement's optimisers, from as many distinct best points, in lockstep
};

}  // namespace vt
