#pragma once
/// A point an optimiser asks for, made into what is simulated and into the
/// record and the value the optimiser is given. Every simulated point is
/// within the bounds and meets every constraint: a request that violates one
/// is projected onto the constraint (SearchSpace::Project) and simulated
/// there; a request with no feasible point near it is not simulated and gets
/// a penalty.
#include <cstddef>
#include <string>
#include <vector>

#include "evaluation.h"
#include "tuning_problem.h"

namespace vt {

struct Candidate {
  ParamMap requested;  ///< every parameter, as asked for
  ParamMap params;     ///< every parameter, where it is simulated
  double violation{0.0};
  bool feasible{true};
};

class CandidateRecords {
 public:
  /// `objectives`: a multi-objective job's number of terms, else 0.
  CandidateRecords(const SearchSpace& space, size_t objectives) : space_(space), objectives_(objectives) {}

  /// The unit-cube point x resolved against the bounds and constraints.
  Candidate Resolve(const double* x) const;
  /// The value a scalar optimiser is given for a simulated feasible point:
  /// the objective, times the penalty factor unless the optimiser sees the
  /// constraints itself (`native_constraints`).
  static double SearchValue(const Candidate& c, const EvaluationOutcome& out, bool native_constraints);
  /// Everything but the index, timing and best-so-far fields; `out` is
  /// ignored (may be null) when c is infeasible.
  EvaluationRecord Record(const Candidate& c, const EvaluationOutcome* out, const std::string& stage,
                          bool native_constraints) const;
  /// What a pagmo stage is given: the search value, or each objective with
  /// the same constraint penalty factor.
  std::vector<double> SearchVector(const EvaluationRecord& e) const;
  /// Whether a stored record is the evaluation of c (a resumed job's replay).
  bool Replays(const EvaluationRecord& stored, const Candidate& c) const;
  /// The space's base with the searched parameters overlaid.
  ParamMap WithBase(const ParamMap& searched) const;

 private:
  const SearchSpace& space_;
  size_t objectives_;
};

}  // namespace vt
