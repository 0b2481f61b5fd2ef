#pragma once
/// Several local NLopt optimisers from distinct start points, stepped in
/// lockstep: each Ask takes every running optimiser's next point, in
/// optimiser order, and the round is simulated as one batch. The points and
/// their order depend only on the values, so one thread and many give the
/// same evaluations; the batch is what uses the threads, which a single local
/// method (each point depending on the last value) cannot. Every optimiser
/// may use the whole stage budget: while all run they share it evenly, and
/// when one converges the others go on with what it left.
#include <memory>
#include <vector>

#include "nlopt_lockstep.h"
#include "nlopt_setup.h"
#include "optimizer.h"

namespace vt {

class LockstepRefinement final : public Optimizer {
 public:
  LockstepRefinement(const SearchSpace& space, NloptStageSettings settings, std::vector<Point> starts);

  std::optional<Batch> Ask(PointBoard& board) override;
  void Tell(std::span<const Told> told) override;
  bool Converged() override;
  /// A stop leaves the last round's points unasked.
  std::vector<Point> Unused() const override { return round_; }

 private:
  NloptSetup setup_;
  std::vector<std::unique_ptr<LockstepOptimizer>> runs_;
  std::vector<size_t> asking_;  ///< the optimisers of the last round
  std::vector<Point> round_;    ///< their points
};

}  // namespace vt
