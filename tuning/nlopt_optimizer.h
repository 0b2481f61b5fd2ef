#pragma once
/// One NLopt algorithm as an Optimizer: it runs on a thread of its own
/// (nlopt_lockstep.h) and asks for one point at a time; with more than one
/// thread a lookahead (nlopt_lookahead.h) adds the points it will ask for
/// next, to be simulated together with the one it asks for now. NLopt only
/// ever sees exact values in its own request order, so the path is the same
/// whatever the thread count.
#include <memory>
#include <optional>
#include <vector>

#include "nlopt_lockstep.h"
#include "nlopt_lookahead.h"
#include "nlopt_setup.h"
#include "optimizer.h"

namespace vt {

struct NloptOptimizerOptions {
  NloptStageSettings settings;
  std::vector<double> x0;
  std::optional<unsigned> seed;  ///< nlopt::srand before the run (the stochastic algorithms)
  size_t max_lookahead{1};       ///< MaxLookahead of the job
  long end{0};                   ///< the evaluation count at which the stage stops
  double guess{1.0};             ///< the dry runs' first value for an unknown point
};

class NloptOptimizer final : public Optimizer {
 public:
  NloptOptimizer(const SearchSpace& space, NloptOptimizerOptions options);

  std::optional<Batch> Ask(PointBoard& board) override;
  void Tell(std::span<const Told> told) override;
  bool Converged() override;
  std::vector<Point> Unused() const override { return speculated_; }

 private:
  std::vector<Point> Lookahead(const Point& x, PointBoard& board);
  void SettleSpeculation(PointBoard& board);

  NloptSetup setup_;
  NloptOptimizerOptions options_;
  LookaheadDepth depth_;
  std::vector<Point> xs_;          ///< every point the real run asked for, in order
  std::vector<double> values_;     ///< what it was told
  double worst_;                   ///< the dry runs' guess for an unknown point
  std::vector<Point> speculated_;  ///< the last lookahead's points
  size_t used_{0};                 ///< how many of them the real run took
  std::optional<Point> asked_;     ///< the point of the last Ask
  LockstepOptimizer run_;          ///< last: its thread starts in the constructor
};

}  // namespace vt
