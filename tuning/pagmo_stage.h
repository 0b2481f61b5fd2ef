#pragma once
/// A pagmo2 population algorithm as one stage of a tuning job, evaluated a
/// generation at a time on every thread of the job.
///
/// pagmo's cmaes, xnes, sade and moead ask for fitness one point at a time
/// inside evolve(), so the stage runs each generation twice. First a dry pass
/// on a copy of the algorithm (same random state) with a problem that only
/// records the points asked for and answers what is already known; those
/// points are simulated together (Prefetch). Then the real pass, whose requests
/// are the same points in the same order and are answered from what was
/// prefetched. An algorithm whose later requests depend on earlier values
/// within a generation (moead) makes the dry pass guess; the guesses that were
/// wrong are simply evaluated in a next dry round, up to the job's thread count
/// at a time. Either way every value pagmo sees is exact and in request order,
/// so the run does not depend on the thread count.
///
/// Population size P = clamp(round(sqrt(max_evals)), 8, 64) (nsga2: rounded up
/// to a multiple of 4); the first generation is the defaults plus P - 1 points
/// drawn uniformly in the unit cube; generations run until the budget is spent,
/// about ceil(max_evals / P) - 1 of them.
#include <cstddef>
#include <optional>
#include <vector>

#include "tuning_spec.h"

namespace vt {

/// What a pagmo stage needs from the tuning run. Points are in the unit cube.
class GenerationEvaluator {
 public:
  virtual ~GenerationEvaluator() = default;
  /// The fitness pagmo gets for x, counted and reported as the next
  /// evaluation. Throws to end the stage (budget, cancel, error).
  virtual std::vector<double> Fitness(const std::vector<double>& x) = 0;
  /// The fitness of the request `position` places ahead if it is known
  /// without simulating (replayed, prefetched or infeasible), else nullopt.
  virtual std::optional<std::vector<double>> Known(const std::vector<double>& x, size_t position) = 0;
  /// Simulates these points together so that Fitness finds them.
  virtual void Prefetch(const std::vector<std::vector<double>>& xs) = 0;
  /// Evaluations the budget still allows.
  virtual long Remaining() const = 0;
  /// Threads the simulations run on.
  virtual int Threads() const = 0;
};

struct PagmoStageOptions {
  Algorithm algorithm{Algorithm::kPagmoCmaes};
  size_t dimension{1};
  size_t objectives{1};  ///< 1, or the number of terms of a multi-objective job
  unsigned seed{1};
  long max_evals{1};          ///< the job's budget, which sizes the population
  std::vector<double> start;  ///< the defaults, the first individual
};

size_t PagmoPopulationSize(Algorithm a, long max_evals);

/// Runs generations until Fitness throws; returns normally (true) only when
/// the algorithm stops asking for points (converged).
bool RunPagmoStage(const PagmoStageOptions& options, GenerationEvaluator& evaluator);

}  // namespace vt
