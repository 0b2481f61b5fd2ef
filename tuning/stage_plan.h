#pragma once
/// The stages of a tuning job: which optimiser runs, from where, and at which
/// evaluation count it stops. A pagmo algorithm runs alone for the whole
/// budget; a local NLopt algorithm runs alone from the defaults; a global one
/// with local_refine, and `auto` (GN_DIRECT_L then LN_BOBYQA), spend
/// kGlobalShare of the budget globally and refine from the best point
/// (LN_COBYLA when the spec has constraints), when the rest leaves room for
/// more than BOBYQA's first model.
#include <cstddef>
#include <string>
#include <vector>

#include "tuning_problem.h"

namespace vt {

struct Stage {
  std::string name;  ///< "global", "local", "pagmo" or "restart"
  Algorithm algorithm{Algorithm::kAuto};
  long end{0};             ///< the evaluation count at which the stage stops
  bool from_best{false};   ///< start at the best point so far, else at the defaults
  int starts{1};           ///< from_best: how many optimisers start from the best distinct points, in lockstep
};

std::vector<Stage> PlanStages(const TuningProblem& problem);

/// The stage that goes on from the best stored point when a resumed job
/// cannot follow its stored path.
Stage RestartStage(const TuningProblem& problem);

/// The points a stage asks for first that do not depend on each other's
/// values: BOBYQA's first quadratic model interpolates x0 and x0 +- step
/// along every axis (NLopt's npt = 2n + 1) before its first step.
size_t KnownFirstBatch(Algorithm algorithm, size_t dimension);

}  // namespace vt
