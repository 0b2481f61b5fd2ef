#pragma once
/// The evaluations of a tuning job. Each point an optimiser asks for is
/// replayed from the store (a resumed job, replay_log.h), taken from what was
/// simulated ahead, or simulated now; then it is counted, kept as the best or
/// on the front, and reported to the sink. Optimisers look points up here
/// (PointBoard) before they ask for them.
#include <atomic>
#include <chrono>
#include <exception>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "best_so_far.h"
#include "candidate.h"
#include "objective.h"
#include "optimizer.h"
#include "pareto_front.h"
#include "replay_log.h"
#include "tuner.h"

namespace vt {

/// Why a stage stopped before its optimiser ended.
enum class StopCause { kNone, kBudget, kTime, kCancel, kReplayMismatch, kError };

class EvaluationLedger final : public PointBoard {
 public:
  EvaluationLedger(const TuningProblem& problem, Objective& objective, const TuneControl& control);

  std::optional<double> KnownValue(const Point& x, bool native_constraints) const override;
  std::optional<std::vector<double>> KnownVector(const Point& x, size_t later) const override;
  size_t Replaying() const override { return replay_.pending(); }
  long Done() const override { return done_; }
  long Remaining() const override { return p_.max_evals - done_; }
  void Forget(std::span<const Point> points) override;

  /// The objective at the defaults: the stored one on resume, else simulated and sent to the sink.
  EvaluationRecord Baseline();
  /// The next counted evaluation of x, or nullopt when the stage must stop
  /// (budget, time, cancel, replay mismatch, an error: stop() says which).
  std::optional<Told> Evaluate(const Point& x, const std::string& stage, bool native_constraints);
  /// Simulates these points together so that Evaluate finds them; false
  /// when that failed (stop() is kError).
  bool SimulateAhead(const std::vector<Point>& xs);
  /// Ends the replay of a resumed job, counting what it did not reach.
  void AbandonReplay();

  StopCause stop() const { return stop_; }
  void ClearStop() { stop_ = StopCause::kNone; }
  const std::exception_ptr& error() const { return error_; }
  const std::atomic<bool>& cancel() const { return cancel_; }
  const CandidateRecords& records() const { return records_; }
  const BestSoFar& best() const { return best_; }
  ParetoFront& front() { return front_; }
  long replayed() const { return replayed_; }
  /// Wall time, earlier attempts included.
  double Seconds() const;

 private:
  using Clock = std::chrono::steady_clock;
  std::nullopt_t Stop(StopCause cause) {
    stop_ = cause;
    return std::nullopt;
  }
  std::optional<Told> Next(const Point& x, const std::string& stage, bool native_constraints);
  void CountReplayed(const EvaluationRecord& e);
  TuningProgress Progress(const std::string& stage) const;

  const TuningProblem& p_;
  Objective& objective_;
  const TuneControl& control_;
  static inline const std::atomic<bool> no_cancel_{false};
  const std::atomic<bool>& cancel_;
  const Clock::time_point start_{Clock::now()};
  CandidateRecords records_;
  ReplayLog replay_;
  BestSoFar best_;
  ParetoFront front_;
  long done_{0}, fresh_{0}, replayed_{0};
  StopCause stop_{StopCause::kNone};
  std::exception_ptr error_;
  struct Ahead {
    EvaluationOutcome outcome;
    double seconds;  ///< the batch's wall time per candidate
  };
  std::map<Point, Ahead> ahead_;  ///< simulated ahead, by unit-cube point
};

}  // namespace vt
