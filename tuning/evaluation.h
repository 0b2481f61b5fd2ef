#pragma once
/// One completed evaluation of a tuning job, as it is reported, stored and, on
/// resume, read back. Its index counts against the budget: 0, 1, ... in the
/// order the optimiser asked for them.
#include <string>
#include <vector>

#include "objective.h"
#include "search_space.h"

namespace vt {

struct EvaluationRecord {
  long index{0};
  std::string stage;         ///< "global", "local", "restart" (resume from best), "baseline", "pagmo"
  ParamMap params;           ///< the searched parameters as simulated: within bounds, constraints met
  ParamMap requested;        ///< what the optimiser asked for when a constraint projection moved it, else empty
  double objective{0.0};     ///< the objective at `params` (finite)
  double search_value{0.0};  ///< what NLopt was given: objective, plus the penalty where constraints are penalised
  std::vector<double> objectives;  ///< a multi-objective job's values at `params`, in the spec's order
  bool feasible{true};  ///< false: no feasible point near the request, nothing simulated, search_value is a penalty
  bool diverged{false};
  std::vector<ScenarioOutcome> scenarios;  ///< per-scenario metrics (records only when runs are kept)
  double seconds{0.0};                     ///< wall time of this evaluation
  long best_index{-1};                     ///< best so far, this one included
  double best_objective{0.0};
};

/// What a progress display needs after each evaluation.
struct TuningProgress {
  long done{0};  ///< evaluations counted so far (replayed ones included)
  long budget{0};
  double best_objective{0.0};
  long best_index{-1};
  double elapsed_seconds{0.0};  ///< this job's wall time, earlier attempts included
  double eta_seconds{0.0};      ///< remaining budget at this attempt's rate
  std::string stage;
};

/// Receives a job's results as they happen (the server stores them and streams
/// them over SSE; the CLI prints progress). Called on the job's thread, in
/// index order. An exception thrown here ends the job with that error after
/// the optimiser has been stopped cleanly.
class TuningSink {
 public:
  virtual ~TuningSink() = default;
  /// The objective at the defaults (and fixed values), once per job; not counted.
  virtual void OnBaseline(const EvaluationRecord& baseline) { (void)baseline; }
  /// Every new evaluation, as it completes. Replayed ones (resume) are not sent again.
  virtual void OnEvaluation(const EvaluationRecord& evaluation, const TuningProgress& progress) = 0;
  /// A stage starts: "global", "local" or "restart", with its algorithm and budget end.
  virtual void OnStage(const std::string& stage, const std::string& algorithm, long budget_end) {
    (void)stage, (void)algorithm, (void)budget_end;
  }
  /// keep_runs = "best": the best point re-simulated with its full records, at the end.
  virtual void OnBestRuns(const EvaluationRecord& best) { (void)best; }
};

}  // namespace vt
