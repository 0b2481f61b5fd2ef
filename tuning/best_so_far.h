#pragma once
/// The best feasible evaluation of a job so far, and (for a refinement with
/// local_starts > 1) the best distinct points to start its optimisers from.
#include <cstddef>
#include <optional>
#include <vector>

#include "candidate.h"
#include "evaluation.h"

namespace vt {

class BestSoFar {
 public:
  /// `ranked`: keep the best points for StartPoints (local_starts > 1).
  explicit BestSoFar(bool ranked) : ranked_(ranked) {}

  /// Whether e would become the best: feasible and strictly lower.
  bool Improves(const EvaluationRecord& e) const { return e.feasible && (!best_ || e.objective < best_->objective); }
  /// e's best-so-far fields, this one included.
  void Stamp(EvaluationRecord& e) const;
  /// Counts e: the best if it improves, ranked if feasible. Returns whether it became the best.
  bool Offer(const EvaluationRecord& e);
  /// The defaults as a start point, ranked after every evaluation that ties them.
  void OfferDefaults(const EvaluationRecord& baseline);
  /// The best keeps its metrics only: the records of its runs are dropped.
  void DropRecords();

  const std::optional<EvaluationRecord>& best() const { return best_; }

  /// The unit-cube point a refinement starts from: the best point so far, or
  /// the defaults when the baseline beat every evaluation (the result is then
  /// never worse) or `from_best` is false.
  std::vector<double> StartPoint(bool from_best, const EvaluationRecord& baseline,
                                 const CandidateRecords& records, const SearchSpace& space) const;
  /// Up to `k` start points for a lockstep refinement: the best point so far
  /// (as StartPoint), then the next best ones that lie at least
  /// kStartSeparation from every one taken (in the unit box, largest
  /// coordinate difference), so their first trust regions do not overlap.
  std::vector<std::vector<double>> StartPoints(size_t k, const CandidateRecords& records,
                                               const SearchSpace& space) const;

 private:
  struct Ranked {
    double objective;
    long index;  ///< the defaults: after every evaluation
    ParamMap params;
  };
  void Rank(double objective, long index, const ParamMap& params);

  bool ranked_;
  std::optional<EvaluationRecord> best_;
  std::vector<Ranked> ranking_;  ///< the kRanked best feasible points, best first
};

}  // namespace vt
