#pragma once
// Objectives and sinks shared by the tuner's tests: a bowl with a known
// minimum, and a sink that keeps what a store would keep.
#include <cmath>
#include <mutex>
#include <vector>

#include "tuning/tuner.h"

namespace vt::testing {

/// f = log(a / 2)^2 + (b - 1.5)^2 + 0.5 (c - 7)^2 over a in [0.01, 100] (log),
/// b in [-5, 5], c in [0, 10]: minimum 0 at (2, 1.5, 7). Records every point.
class BowlObjective final : public Objective {
 public:
  std::optional<EvaluationOutcome> Evaluate(const ParamMap& p, bool, const std::atomic<bool>&) override {
    points.push_back(p);
    EvaluationOutcome out;
    const double a = p.at("a"), b = p.at("b"), c = p.at("c");
    out.objective = std::pow(std::log(a / 2.0), 2) + std::pow(b - 1.5, 2) + 0.5 * std::pow(c - 7.0, 2);
    return out;
  }
  std::vector<ParamMap> points;
};

inline SearchSpace BowlSpace(std::vector<RatioConstraint> constraints = {}) {
  return SearchSpace({{"a", 0.01, 100.0, true}, {"b", -5.0, 5.0, false}, {"c", 0.0, 10.0, false}},
                     {{"a", 0.1}, {"b", -4.0}, {"c", 1.0}}, std::move(constraints));
}

inline TuningProblem BowlProblem(Algorithm a, long max_evals, std::vector<RatioConstraint> constraints = {}) {
  return {.space = BowlSpace(std::move(constraints)), .algorithm = a, .max_evals = max_evals, .seed = 7,
          .keep_runs = KeepRuns::kNone};
}

/// The bowl, recording the size of every batch it is given and every point it simulates.
class BatchRecordingBowl final : public Objective {
 public:
  std::optional<EvaluationOutcome> Evaluate(const ParamMap& p, bool keep, const std::atomic<bool>& c) override {
    return bowl.Evaluate(p, keep, c);
  }
  std::vector<std::optional<EvaluationOutcome>> EvaluateBatch(const std::vector<ParamMap>& candidates, bool keep,
                                                              const std::atomic<bool>& cancel) override {
    batches.push_back(candidates.size());
    return Objective::EvaluateBatch(candidates, keep, cancel);
  }
  size_t Simulated() const { return bowl.points.size(); }
  size_t InBatchesOfAtLeastTwo() const {
    size_t n = 0;
    for (size_t b : batches) n += b >= 2 ? b : 0;
    return n;
  }
  BowlObjective bowl;
  std::vector<size_t> batches;
};

/// Keeps every reported evaluation, as the database does.
class RecordingSink : public TuningSink {
 public:
  void OnBaseline(const EvaluationRecord& b) override { baseline = b; }
  void OnEvaluation(const EvaluationRecord& e, const TuningProgress& p) override {
    evaluations.push_back(e);
    progress.push_back(p);
  }
  void OnBestRuns(const EvaluationRecord& best) override { best_runs.push_back(best); }
  std::optional<EvaluationRecord> baseline;
  std::vector<EvaluationRecord> evaluations;
  std::vector<TuningProgress> progress;
  std::vector<EvaluationRecord> best_runs;
};

/// paper-case1 and paper-case2 shortened to `T` seconds (the tests' budget).
inline std::vector<Scenario> ShortPaperCases(double T) {
  std::vector<Scenario> out;
  for (const char* name : {"paper-case1", "paper-case2"}) {
    Scenario s = FindScenario(name);
    s.T = T;
    s.settle_time = 0.0;
    out.push_back(s);
  }
  return out;
}

}  // namespace vt::testing
