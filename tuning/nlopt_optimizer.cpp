#include "nlopt_optimizer.h"

#include <algorithm>

#include "stage_plan.h"

namespace vt {

NloptOptimizer::NloptOptimizer(const SearchSpace& space, NloptOptimizerOptions options)
    : setup_(space, options.settings),
      options_(std::move(options)),
      depth_(options_.max_lookahead, KnownFirstBatch(options_.settings.algorithm, space.size())),
      worst_(options_.guess),
      run_(setup_.Make(), options_.x0, options_.seed) {}

std::optional<Batch> NloptOptimizer::Ask(PointBoard& board) {
  asked_ = run_.Request();
  if (!asked_) return std::nullopt;
  Batch batch;
  // Only a point that would be simulated now (not replayed, not known) is
  // worth a lookahead, and only with threads to simulate several.
  if (options_.max_lookahead > 1 && board.Replaying() == 0 &&
      !board.KnownValue(*asked_, options_.settings.native_constraints))
    batch.ahead = Lookahead(*asked_, board);
  batch.points.push_back(*asked_);
  return batch;
}

void NloptOptimizer::Tell(std::span<const Told> told) {
  const double value = told.front().record.search_value;
  if (told.front().ahead && std::find(speculated_.begin(), speculated_.end(), *asked_) != speculated_.end()) ++used_;
  xs_.push_back(std::move(*asked_));
  values_.push_back(value);
  worst_ = std::max(worst_, value);
  run_.Answer(value);
}

bool NloptOptimizer::Converged() {
  if (run_.error()) ThrowNloptError(run_.error(), options_.settings.algorithm);
  return run_.converged();
}

/// The points the run will ask for after x (x first) when x is to be
/// simulated now, else none.
std::vector<Point> NloptOptimizer::Lookahead(const Point& x, PointBoard& board) {
  SettleSpeculation(board);
  // Nothing past the stage's end (every stage ends within max_evals): the
  // real run could not ask for it.
  const size_t room = static_cast<size_t>(std::max(0L, options_.end - board.Done()));
  const size_t want = std::min(depth_.Next(xs_.size()), room);
  if (want < 2) return {};
  const bool native = options_.settings.native_constraints;
  const DryOracle oracle = [&](size_t position, const Point& y) -> DryAnswer {
    if (position < xs_.size()) {
      if (y != xs_[position]) return {.value = std::nullopt, .off_path = true};
      return {.value = values_[position]};
    }
    return {.value = board.KnownValue(y, native)};
  };
  std::vector<Point> misses = DryRun(setup_.Make(), options_.x0, oracle, want, worst_, options_.seed);
  if (misses.empty() || misses.front() != x) return {};
  std::vector<Point> unique;
  for (Point& m : misses) {
    if (std::find(unique.begin(), unique.end(), m) == unique.end()) unique.push_back(std::move(m));
  }
  speculated_ = unique;
  used_ = 0;
  return unique;
}

/// Tells the depth how the last lookahead fared and drops the points the
/// real run did not take (the guesses led elsewhere).
void NloptOptimizer::SettleSpeculation(PointBoard& board) {
  if (speculated_.empty()) return;
  depth_.Report(speculated_.size(), used_);
  board.Forget(speculated_);
  speculated_.clear();
}

}  // namespace vt
