#pragma once
/// The non-dominated feasible evaluations of a multi-objective job, in index order.
#include <cstddef>
#include <vector>

#include "evaluation.h"

namespace vt {

/// One non-dominated evaluation of a multi-objective job.
struct ParetoPoint {
  long index{0};
  ParamMap params;  ///< searched parameters plus the fixed ones
  std::vector<double> objectives;
};

class ParetoFront {
 public:
  /// `objectives`: the job's number of terms; 0 keeps nothing (a scalar job).
  explicit ParetoFront(size_t objectives) : objectives_(objectives) {}
  /// Keeps e unless it is infeasible, diverged or dominated (or equal to a kept point); drops what it dominates.
  void Offer(const EvaluationRecord& e);
  /// The front, each point's parameters completed with `fixed`.
  std::vector<ParetoPoint> Take(const ParamMap& fixed);

 private:
  size_t objectives_;
  std::vector<ParetoPoint> front_;
};

}  // namespace vt
