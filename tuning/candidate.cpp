#include "candidate.h"

namespace vt {

Candidate CandidateRecords::Resolve(const double* x) const {
  Candidate c;
  c.requested = c.params = space_.ToParams(x);
  c.violation = space_.Violation(c.requested);
  c.feasible = space_.Project(c.params);
  return c;
}

double CandidateRecords::SearchValue(const Candidate& c, const EvaluationOutcome& out, bool native_constraints) {
  return native_constraints ? out.objective : out.objective * (1.0 + kConstraintPenalty * c.violation);
}

EvaluationRecord CandidateRecords::Record(const Candidate& c, const EvaluationOutcome* out, const std::string& stage,
                                          bool native_constraints) const {
  EvaluationRecord e;
  e.stage = stage;
  e.params = space_.Searched(c.params);
  if (c.violation > 0.0) e.requested = space_.Searched(c.requested);
  e.feasible = c.feasible;
  if (c.feasible) {
    e.objective = out->objective;
    e.objectives = out->objectives;
    e.diverged = out->diverged;
    e.scenarios = out->scenarios;
    e.search_value = SearchValue(c, *out, native_constraints);
  } else {
    e.objective = e.search_value = 2.0 * kDivergencePenalty * (1.0 + c.violation);
    e.objectives.assign(objectives_, e.objective);
  }
  return e;
}

std::vector<double> CandidateRecords::SearchVector(const EvaluationRecord& e) const {
  if (objectives_ == 0) return {e.search_value};
  if (!e.feasible) return e.objectives;
  const double factor = e.requested.empty() ? 1.0 : 1.0 + kConstraintPenalty * space_.Violation(WithBase(e.requested));
  std::vector<double> v = e.objectives;
  for (double& o : v) o *= factor;
  return v;
}

bool CandidateRecords::Replays(const EvaluationRecord& stored, const Candidate& c) const {
  return stored.params == space_.Searched(c.params) && stored.objectives.size() == objectives_;
}

ParamMap CandidateRecords::WithBase(const ParamMap& searched) const {
  ParamMap all = space_.base();
  for (const auto& [k, v] : searched) all[k] = v;
  return all;
}

}  // namespace vt
