#include "lockstep_refinement.h"

#include <algorithm>

namespace vt {

LockstepRefinement::LockstepRefinement(const SearchSpace& space, NloptStageSettings settings,
                                       std::vector<Point> starts)
    : setup_(space, settings) {
  for (Point& x0 : starts) runs_.push_back(std::make_unique<LockstepOptimizer>(setup_.Make(), std::move(x0)));
}

std::optional<Batch> LockstepRefinement::Ask(PointBoard& board) {
  asking_.clear();
  round_.clear();
  for (size_t k = 0; k < runs_.size(); ++k) {
    if (std::optional<Point> x = runs_[k]->Request()) {
      asking_.push_back(k);
      round_.push_back(std::move(*x));
    }
  }
  if (round_.empty()) return std::nullopt;
  Batch batch{.points = round_};
  // Simulate together what will be simulated: not the replayed points,
  // nothing past the budget.
  const size_t replayed = board.Replaying();
  const size_t last = std::min(round_.size(), static_cast<size_t>(std::max(0L, board.Remaining())));
  if (replayed < last) batch.ahead.assign(round_.begin() + static_cast<long>(replayed), round_.begin() + static_cast<long>(last));
  return batch;
}

void LockstepRefinement::Tell(std::span<const Told> told) {
  for (size_t i = 0; i < told.size(); ++i) runs_[asking_[i]]->Answer(told[i].record.search_value);
}

bool LockstepRefinement::Converged() {
  // Every optimiser has ended on its own: their outcomes are settled.
  bool all = true;
  for (const std::unique_ptr<LockstepOptimizer>& r : runs_) {
    if (r->error()) ThrowNloptError(r->error(), setup_.settings().algorithm);
    all = all && r->converged();
  }
  return all;
}

}  // namespace vt
