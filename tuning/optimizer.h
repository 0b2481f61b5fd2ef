#pragma once
/// The interface every search algorithm of a tuning job sits behind: it asks
/// for a batch of points and is told their values (optuna's BaseSampler and
/// pagmo's algorithm/population split). The driver (tuner.cpp) evaluates the
/// points in order, counts and reports them, and knows none of the algorithms.
///
/// Points are in the unit cube. Every point an optimiser asks for is counted
/// as the next evaluation, in order, unless the driver stops the stage first
/// (budget, time, cancel, a failed simulation); `ahead` points are only
/// simulated together with them, so that later requests find them.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "evaluation.h"

namespace vt {

using Point = std::vector<double>;

struct Batch {
  std::vector<Point> points{};  ///< to evaluate and count now, in this order
  std::vector<Point> ahead{};   ///< to simulate together with them (a guess at later requests)
};

struct Told {
  EvaluationRecord record;  ///< the evaluation of the point asked for
  bool ahead{false};        ///< it had been simulated ahead
};

/// What an optimiser may look up about points before it asks for them.
class PointBoard {
 public:
  virtual ~PointBoard() = default;
  /// The search value x would be told without simulating it (infeasible, or
  /// simulated ahead), else nullopt.
  virtual std::optional<double> KnownValue(const Point& x, bool native_constraints) const = 0;
  /// The fitness vector of the request `later` places after the next one when
  /// it is known without simulating (replayed, infeasible or simulated ahead);
  /// nullopt also when the replay holds another point there.
  virtual std::optional<std::vector<double>> KnownVector(const Point& x, size_t later) const = 0;
  /// Stored evaluations of a resumed job still to be replayed.
  virtual size_t Replaying() const = 0;
  /// Evaluations counted so far.
  virtual long Done() const = 0;
  /// Evaluations the budget still allows.
  virtual long Remaining() const = 0;
  /// Drops points simulated ahead that will not be asked for.
  virtual void Forget(std::span<const Point> points) = 0;
};

class Optimizer {
 public:
  virtual ~Optimizer() = default;
  /// The next points, or nullopt once the algorithm has ended on its own.
  virtual std::optional<Batch> Ask(PointBoard& board) = 0;
  /// The evaluations of the last Ask's points, in order.
  virtual void Tell(std::span<const Told> told) = 0;
  /// After Ask returned nullopt: it converged (not its budget). Throws
  /// std::runtime_error naming the algorithm when it failed.
  virtual bool Converged() = 0;
  /// Points simulated ahead that will not be asked for any more: the driver
  /// forgets them.
  virtual std::vector<Point> Unused() const = 0;
};

}  // namespace vt
