#pragma once
/// A pagmo2 population algorithm as the Optimizer of a tuning job, evaluated
/// a generation at a time on every thread of the job.
///
/// pagmo's cmaes, xnes, sade and moead ask for fitness one point at a time
/// inside evolve(), so each Ask runs the generation as a dry pass on a copy of
/// the algorithm (same random state), answering what is known: the values
/// told so far in this generation, replayed, infeasible or simulated-ahead
/// points, and a guess for the rest. The points up to the first unknown one
/// are exact requests and are asked for; the unknown ones are simulated ahead
/// together. Once a dry pass knows the whole generation and it has been told,
/// the real evolve() runs on those values. An algorithm whose later requests
/// depend on earlier values within a generation (moead) makes the dry pass
/// guess; the guesses that were wrong are simply simulated in a next dry
/// round, up to the job's thread count at a time. Either way every value
/// pagmo sees is exact and in request order, so the run does not depend on
/// the thread count.
///
/// Population size P = clamp(round(sqrt(max_evals)), 8, 64) (nsga2: rounded up
/// to a multiple of 4); the first generation is the defaults plus P - 1 points
/// drawn uniformly in the unit cube; generations run until the budget is spent,
/// about ceil(max_evals / P) - 1 of them.
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "candidate.h"
#include "optimizer.h"
#include "tuning_spec.h"

namespace vt {

struct PagmoStageOptions {
  Algorithm algorithm{Algorithm::kPagmoCmaes};
  size_t dimension{1};
  size_t objectives{1};  ///< 1, or the number of terms of a multi-objective job
  unsigned seed{1};
  long max_evals{1};          ///< the job's budget, which sizes the population
  std::vector<double> start;  ///< the defaults, the first individual
  int threads{1};             ///< how many simulations run at once
};

size_t PagmoPopulationSize(Algorithm a, long max_evals);

class PagmoOptimizer final : public Optimizer {
 public:
  /// `records` turns a told evaluation into pagmo's fitness vector.
  PagmoOptimizer(const PagmoStageOptions& options, const CandidateRecords& records);
  ~PagmoOptimizer() override;

  std::optional<Batch> Ask(PointBoard& board) override;
  void Tell(std::span<const Told> told) override;
  bool Converged() override { return converged_; }
  std::vector<Point> Unused() const override { return {}; }

 private:
  struct State;  // pagmo's algorithm, population and problem
  std::unique_ptr<State> state_;
  bool converged_{false};
};

}  // namespace vt
