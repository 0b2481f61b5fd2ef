#pragma once
/// What `vesseltune tune` (local or --server) and `vesseltune nightly` show on
/// stderr while a tuning job runs. On a terminal: one progress bar redrawn in
/// place (evaluations done of the budget, best objective, stage, elapsed, ETA)
/// with the job's messages printed above it. Otherwise (a pipe, a log file,
/// TERM=dumb): the plain lines "tune: 40/200 evaluations, best ..., eta 12 s",
/// one every 5% of the budget. Both end with the job's stop reason.
#include <chrono>
#include <cstdio>
#include <string>

namespace vt {

/// One evaluation's progress, as the tuner reports it and the event stream
/// carries it (ProgressToJson).
struct TuneProgressPoint {
  long done{0};
  long budget{0};
  double best_objective{0.0};
  long best_index{-1};  ///< -1: no best yet
  double elapsed_seconds{0.0};
  double eta_seconds{0.0};
  std::string stage;
};

class TuneProgress {
 public:
  /// `bar`: draw the bar (see UseBar) instead of lines.
  TuneProgress(std::FILE* out, bool bar);
  /// True when stderr is a terminal that can redraw a line.
  static bool UseBar();

  /// A message of its own ("tune: job 4 is running"), above the bar.
  void Message(const std::string& text);
  void Baseline(double objective);
  void Stage(const std::string& stage, const std::string& algorithm, long budget_end);
  void Evaluation(const TuneProgressPoint& p);
  /// Ends the bar and prints "tune: stopped: REASON (what it means)".
  void Finish(const std::string& stop_reason);

 private:
  void Draw(bool force);
  void ClearBar();

  std::FILE* out_;
  bool bar_;
  bool drawn_{false};
  TuneProgressPoint last_;
  std::string algorithm_;
  std::chrono::steady_clock::time_point last_draw_{};
};

/// "budget" -> "the evaluation budget is spent", and so on for the tuner's
/// stop reasons; an unknown reason is returned as it is.
std::string DescribeStopReason(const std::string& reason);

}  // namespace vt
