#include "best_so_far.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vt {

void BestSoFar::Stamp(EvaluationRecord& e) const {
  const bool improved = Improves(e);
  e.best_index = improved ? e.index : (best_ ? best_->index : -1);
  e.best_objective = improved ? e.objective : (best_ ? best_->objective : e.objective);
}

bool BestSoFar::Offer(const EvaluationRecord& e) {
  const bool improved = Improves(e);
  if (improved) best_ = e;
  if (e.feasible) Rank(e.objective, e.index, e.params);
  return improved;
}

void BestSoFar::OfferDefaults(const EvaluationRecord& baseline) {
  Rank(baseline.objective, std::numeric_limits<long>::max(), baseline.params);
}

void BestSoFar::DropRecords() {
  if (!best_) return;
  for (ScenarioOutcome& s : best_->scenarios) s.record = Record{};
}

/// Keeps the kRanked best feasible points (the defaults included), by
/// objective, earlier first on ties and the defaults after every evaluation
/// that ties them (as StartPoint).
void BestSoFar::Rank(double objective, long index, const ParamMap& params) {
  constexpr size_t kRanked = 64;
  if (!ranked_ || !std::isfinite(objective)) return;
  const auto before = [](const Ranked& a, const Ranked& b) {
    return a.objective < b.objective || (a.objective == b.objective && a.index < b.index);
  };
  Ranked r{objective, index, params};
  ranking_.insert(std::upper_bound(ranking_.begin(), ranking_.end(), r, before), std::move(r));
  if (ranking_.size() > kRanked) ranking_.pop_back();
}

std::vector<double> BestSoFar::StartPoint(bool from_best, const EvaluationRecord& baseline,
                                          const CandidateRecords& records, const SearchSpace& space) const {
  const bool best_beats_defaults = best_ && best_->objective <= baseline.objective;
  return space.ToUnit(from_best && best_beats_defaults ? records.WithBase(best_->params) : space.base());
}

std::vector<std::vector<double>> BestSoFar::StartPoints(size_t k, const CandidateRecords& records,
                                                        const SearchSpace& space) const {
  constexpr double kStartSeparation = 0.1;  // twice a refinement's initial step
  std::vector<std::vector<double>> starts;
  for (const Ranked& r : ranking_) {
    if (starts.size() >= k) break;
    std::vector<double> x = space.ToUnit(records.WithBase(r.params));
    const bool apart = std::all_of(starts.begin(), starts.end(), [&](const std::vector<double>& y) {
      double d = 0.0;
      for (size_t i = 0; i < x.size(); ++i) d = std::max(d, std::abs(x[i] - y[i]));
      return d >= kStartSeparation;
    });
    if (apart) starts.push_back(std::move(x));
  }
  return starts;
}

}  // namespace vt
