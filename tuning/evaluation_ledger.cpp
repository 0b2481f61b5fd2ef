#include "evaluation_ledger.h"

#include <algorithm>

namespace vt {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

EvaluationLedger::EvaluationLedger(const TuningProblem& problem, Objective& objective, const TuneControl& control)
    : p_(problem),
      objective_(objective),
      control_(control),
      cancel_(control.cancel ? *control.cancel : no_cancel_),
      records_(problem.space, problem.objectives),
      replay_(control.prior),
      best_(problem.local_starts > 1),
      front_(problem.objectives) {}

double EvaluationLedger::Seconds() const { return control_.prior_seconds + SecondsSince(start_); }

std::optional<double> EvaluationLedger::KnownValue(const Point& x, bool native) const {
  const Candidate c = records_.Resolve(x.data());
  if (!c.feasible) return records_.Record(c, nullptr, "", native).search_value;
  const auto it = ahead_.find(x);
  if (it == ahead_.end()) return std::nullopt;
  return CandidateRecords::SearchValue(c, it->second.outcome, native);
}

std::optional<std::vector<double>> EvaluationLedger::KnownVector(const Point& x, size_t later) const {
  const Candidate c = records_.Resolve(x.data());
  if (const EvaluationRecord* stored = replay_.Peek(later)) {
    if (records_.Replays(*stored, c)) return records_.SearchVector(*stored);
    return std::nullopt;  // the real request ends the replay there
  }
  if (!c.feasible) return records_.SearchVector(records_.Record(c, nullptr, "", false));
  const auto it = ahead_.find(x);
  if (it == ahead_.end()) return std::nullopt;
  return records_.SearchVector(records_.Record(c, &it->second.outcome, "", false));
}

void EvaluationLedger::Forget(std::span<const Point> points) {
  for (const Point& y : points) ahead_.erase(y);
}

void EvaluationLedger::AbandonReplay() {
  for (const EvaluationRecord& e : replay_.Abandon()) CountReplayed(e);
}

EvaluationRecord EvaluationLedger::Baseline() {
  if (control_.prior_baseline) {
    best_.OfferDefaults(*control_.prior_baseline);
    return *control_.prior_baseline;
  }
  EvaluationRecord b;
  b.index = -1;
  b.stage = "baseline";
  b.params = p_.space.Searched(p_.space.base());
  const auto t0 = Clock::now();
  std::optional<EvaluationOutcome> out = objective_.Evaluate(p_.space.base(), false, cancel_);
  if (out) {
    b.objective = b.search_value = out->objective;
    b.diverged = out->diverged;
    b.scenarios = std::move(out->scenarios);
  }
  b.seconds = SecondsSince(t0);
  if (control_.sink) control_.sink->OnBaseline(b);
  best_.OfferDefaults(b);
  return b;
}

std::optional<Told> EvaluationLedger::Evaluate(const Point& x, const std::string& stage, bool native) {
  if (cancel_.load()) return Stop(StopCause::kCancel);
  if (done_ >= p_.max_evals) return Stop(StopCause::kBudget);
  if (p_.max_seconds > 0.0 && Seconds() >= p_.max_seconds) return Stop(StopCause::kTime);
  try {
    return Next(x, stage, native);
  } catch (...) {
    error_ = std::current_exception();
    return Stop(StopCause::kError);
  }
}

/// The record of the point an optimiser asks for next: replayed from the
/// store, taken from what was simulated ahead, or simulated now.
std::optional<Told> EvaluationLedger::Next(const Point& x, const std::string& stage, bool native) {
  const Candidate c = records_.Resolve(x.data());
  if (const EvaluationRecord* stored = replay_.Peek()) {
    if (!records_.Replays(*stored, c)) return Stop(StopCause::kReplayMismatch);
    replay_.Advance();
    CountReplayed(*stored);
    return Told{.record = *stored};
  }
  const auto t0 = Clock::now();
  Told t;
  if (c.feasible) {
    std::optional<EvaluationOutcome> out;
    double seconds = 0.0;
    if (auto it = ahead_.find(x); it != ahead_.end()) {
      t.ahead = true;
      out = std::move(it->second.outcome);
      seconds = it->second.seconds;
      ahead_.erase(it);
    } else {
      out = objective_.Evaluate(c.params, p_.keep_runs == KeepRuns::kAll, cancel_);
      if (!out) return Stop(StopCause::kCancel);  // cut short: not counted, not stored
      seconds = SecondsSince(t0);
    }
    t.record = records_.Record(c, &*out, stage, native);
    t.record.seconds = seconds;
  } else {
    t.record = records_.Record(c, nullptr, stage, native);
    t.record.seconds = SecondsSince(t0);
  }
  EvaluationRecord& e = t.record;
  e.index = done_;
  ++done_;
  ++fresh_;
  best_.Stamp(e);
  const bool improved = best_.Offer(e);
  front_.Offer(e);
  if (control_.sink) control_.sink->OnEvaluation(e, Progress(stage));
  if (improved) best_.DropRecords();  // metrics only in memory
  return t;
}

void EvaluationLedger::CountReplayed(const EvaluationRecord& e) {
  ++done_;
  ++replayed_;
  best_.Offer(e);
  front_.Offer(e);
}

/// Simulates these points together so that Next finds them; false when
/// that failed (stop_ says so).
bool EvaluationLedger::SimulateAhead(const std::vector<Point>& xs) {
  std::vector<ParamMap> batch;
  std::vector<Point> keys;
  for (const Point& x : xs) {
    if (ahead_.count(x) || std::find(keys.begin(), keys.end(), x) != keys.end()) continue;
    Candidate c = records_.Resolve(x.data());
    if (!c.feasible) continue;
    batch.push_back(std::move(c.params));
    keys.push_back(x);
  }
  if (batch.empty() || cancel_.load()) return true;
  try {
    const auto t0 = Clock::now();
    std::vector<std::optional<EvaluationOutcome>> outs =
        objective_.EvaluateBatch(batch, p_.keep_runs == KeepRuns::kAll, cancel_);
    const double each = SecondsSince(t0) / static_cast<double>(batch.size());
    for (size_t i = 0; i < keys.size(); ++i) {
      if (outs[i]) ahead_.emplace(keys[i], Ahead{std::move(*outs[i]), each});
    }
    return true;
  } catch (...) {
    error_ = std::current_exception();
    Stop(StopCause::kError);
    return false;
  }
}

TuningProgress EvaluationLedger::Progress(const std::string& stage) const {
  const std::optional<EvaluationRecord>& best = best_.best();
  const double elapsed = SecondsSince(start_);
  return {.done = done_,
          .budget = p_.max_evals,
          .best_objective = best ? best->objective : 0.0,
          .best_index = best ? best->index : -1,
          .elapsed_seconds = control_.prior_seconds + elapsed,
          .eta_seconds = fresh_ > 0 ? elapsed / static_cast<double>(fresh_) *
                                          static_cast<double>(p_.max_evals - done_)
                                    : 0.0,
          .stage = stage};
}

}  // namespace vt
