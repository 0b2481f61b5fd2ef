#pragma once
/// A prediction of how long a task will take, learnt from the thread CPU time
/// of the tasks already run. A controller's cost per simulation can vary by an
/// order of magnitude with its parameters (tlc's NTD sub-steps follow h1), so a
/// batch handed out in task order often ends with one long task running alone
/// while the other threads wait. Handing the longest predicted tasks out first
/// keeps the threads busy to the end; the values computed do not change, only
/// when each task starts.
///
/// The prediction for a parameter map is the geometric mean time of its k
/// nearest neighbours among the maps measured on the same scenario, in a space
/// where every positive parameter is taken by its logarithm (gains and time
/// steps span decades), every axis is scaled by the range measured on it and
/// weighted by the squared correlation of that axis with the log time: most
/// parameters do not change the cost, and unweighted they would drown the one
/// or two that do (for tlc the NTD step h1, whose sub-step count is h / h1).
#include <cstddef>
#include <map>
#include <vector>

#include "search_space.h"

namespace vt {

class TaskCostModel {
 public:
  /// Predicted CPU seconds of params on the scenario; 0 (no preference) when
  /// nothing comparable was measured there yet.
  double Predict(const ParamMap& params, size_t scenario) const;
  /// Records a measured task.
  void Add(const ParamMap& params, size_t scenario, double cpu_seconds);

 private:
  static constexpr size_t kNeighbours = 3;
  /// Points kept per scenario (the newest; the correlations count all): bounds
  /// the memory and the time of a prediction for long jobs over large ensembles.
  static constexpr size_t kMaxPoints = 1024;
  struct Samples {
    std::vector<std::vector<double>> points;
    std::vector<double> log_seconds;
    std::vector<double> low, high;  ///< per axis, over the points
    // Running sums for each axis's correlation with the log time.
    std::vector<double> sum_f, sum_ff, sum_fy;
    double sum_y{0.0}, sum_yy{0.0}, count{0.0};
    size_t next{0};  ///< the slot the next point replaces once kMaxPoints are kept
    /// Per axis: squared correlation over squared range (0: ignored).
    std::vector<double> Weights() const;
  };
  std::map<size_t, Samples> by_scenario_;
};

/// The order to hand tasks out in: indices sorted by predicted cost, longest
/// first; equal predictions keep their index order.
std::vector<size_t> LongestFirst(const std::vector<double>& predicted);

}  // namespace vt
