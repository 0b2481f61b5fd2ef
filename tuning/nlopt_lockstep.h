#pragma once
/// One NLopt optimiser run on a thread of its own and driven from outside:
/// the job thread takes its requests one by one and answers them, so several
/// optimisers can be stepped in lockstep and their points simulated together.
///
/// NLopt's C API only ever calls the objective (it cannot be asked "what is
/// your next point?"), so the optimiser runs on its own thread and blocks in
/// its objective until Answer or Stop. The values and their order are those
/// the job thread gives, so the path does not depend on timing. Stop ends it
/// with nlopt_force_stop; nothing is thrown through NLopt.
#include <condition_variable>
#include <exception>
#include <mutex>
#include <nlopt.hpp>
#include <optional>
#include <thread>
#include <vector>

#include "nlopt_setup.h"

namespace vt {

class LockstepOptimizer {
 public:
  /// Starts `opt` (configured but for its objective) from x0; `seed`:
  /// nlopt::srand on its thread first (Debian's libnlopt keeps its random
  /// state per thread), for the stochastic algorithms.
  LockstepOptimizer(nlopt::opt opt, std::vector<double> x0, std::optional<unsigned> seed = std::nullopt);
  ~LockstepOptimizer();  ///< stops the optimiser and waits for its thread
  LockstepOptimizer(const LockstepOptimizer&) = delete;
  LockstepOptimizer& operator=(const LockstepOptimizer&) = delete;

  /// Waits for the next point the optimiser asks for; nullopt once it has ended.
  std::optional<std::vector<double>> Request();
  /// The value of the point Request returned; the optimiser goes on.
  void Answer(double value);
  /// Ends the optimiser: its pending and later requests stop it.
  void Stop();

  /// After Request returned nullopt: it stopped on its own tolerance (not
  /// Stop, not its maxeval).
  bool converged() const { return converged_; }
  /// After Request returned nullopt: what NLopt threw that was not a stop.
  std::exception_ptr error() const { return error_; }

 private:
  static double Trampoline(unsigned n, const double* x, double* grad, void* data);
  double Ask(const double* x, unsigned n);
  void Main(nlopt::opt opt, std::vector<double> x0, std::optional<unsigned> seed);

  std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<std::vector<double>> point_;  ///< asked, not yet answered
  std::optional<double> answer_;
  bool stop_{false};
  bool ended_{false};
  bool converged_{false};
  std::exception_ptr error_;
  nlopt::opt* running_{nullptr};  ///< the optimiser on the thread (used on it only)
  std::thread thread_;
};

}  // namespace vt
