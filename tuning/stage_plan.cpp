#include "stage_plan.h"

#include <cmath>

namespace vt {
namespace {

/// What refines a global stage, and what a restart runs.
Algorithm LocalAlgorithm(const TuningProblem& p) {
  if (IsPagmo(p.algorithm)) return p.algorithm;  // a multi-objective job has no scalar refinement
  if (!IsGlobal(p.algorithm) && p.algorithm != Algorithm::kAuto) return p.algorithm;
  return p.space.constraints().empty() ? Algorithm::kBobyqa : Algorithm::kCobyla;
}

}  // namespace

std::vector<Stage> PlanStages(const TuningProblem& p) {
  const Algorithm a = p.algorithm;
  if (IsPagmo(a)) return {{.name = "pagmo", .algorithm = a, .end = p.max_evals}};
  if (!IsGlobal(a) && a != Algorithm::kAuto) return {{.name = "local", .algorithm = a, .end = p.max_evals}};
  const Algorithm global = a == Algorithm::kAuto ? Algorithm::kDirectL : a;
  const bool refine = a == Algorithm::kAuto || p.local_refine;
  const long global_end = static_cast<long>(std::llround(kGlobalShare * static_cast<double>(p.max_evals)));
  // BOBYQA needs 2n + 1 points for its first model: refine only with room for more.
  const long min_local = 2 * static_cast<long>(p.space.size()) + 4;
  if (!refine || p.max_evals - global_end < min_local)
    return {{.name = "global", .algorithm = global, .end = p.max_evals}};
  return {{.name = "global", .algorithm = global, .end = global_end},
          {.name = "local", .algorithm = LocalAlgorithm(p), .end = p.max_evals, .from_best = true,
           .starts = p.local_starts}};
}

Stage RestartStage(const TuningProblem& p) {
  return {.name = "restart", .algorithm = LocalAlgorithm(p), .end = p.max_evals, .from_best = true};
}

size_t KnownFirstBatch(Algorithm algorithm, size_t dimension) {
  return algorithm == Algorithm::kBobyqa ? 2 * dimension + 1 : 0;
}

}  // namespace vt
