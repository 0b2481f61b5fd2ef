#include "nlopt_lockstep.h"

#include <cmath>

namespace vt {

LockstepOptimizer::LockstepOptimizer(nlopt::opt opt, std::vector<double> x0, std::optional<unsigned> seed)
    : thread_(&LockstepOptimizer::Main, this, std::move(opt), std::move(x0), seed) {}

LockstepOptimizer::~LockstepOptimizer() {
  Stop();
  thread_.join();
}

void LockstepOptimizer::Main(nlopt::opt opt, std::vector<double> x0, std::optional<unsigned> seed) {
  bool converged = false;
  std::exception_ptr error;
  try {
    if (seed) nlopt::srand(*seed);
    running_ = &opt;
    opt.set_min_objective(&LockstepOptimizer::Trampoline, this);
    double f = 0.0;
    converged = NloptConverged(opt.optimize(x0, f));
  } catch (const nlopt::forced_stop&) {
    // NLopt's C++ wrapper reports the result of force_stop (Stop) by throwing it.
  } catch (const nlopt::roundoff_limited&) {
    converged = true;  // the local model cannot make progress: as good as converged
  } catch (...) {
    error = std::current_exception();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  ended_ = true;
  converged_ = converged;
  error_ = error;
  cv_.notify_all();
}

double LockstepOptimizer::Trampoline(unsigned n, const double* x, double* grad, void* data) {
  (void)grad;  // derivative-free algorithms only
  return static_cast<LockstepOptimizer*>(data)->Ask(x, n);
}

double LockstepOptimizer::Ask(const double* x, unsigned n) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!stop_) {
    point_.emplace(x, x + n);
    cv_.notify_all();
    cv_.wait(lock, [&] { return answer_.has_value() || stop_; });
  }
  if (!answer_) {
    running_->force_stop();
    return HUGE_VAL;
  }
  const double v = *answer_;
  answer_.reset();
  return v;
}

std::optional<std::vector<double>> LockstepOptimizer::Request() {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait(lock, [&] { return point_.has_value() || ended_; });
  if (!point_) return std::nullopt;
  return point_;
}

void LockstepOptimizer::Answer(double value) {
  std::lock_guard<std::mutex> lock(mutex_);
  point_.reset();
  answer_ = value;
  cv_.notify_all();
}

void LockstepOptimizer::Stop() {
  std::lock_guard<std::mutex> lock(mutex_);
  stop_ = true;
  point_.reset();
  cv_.notify_all();
}

}  // namespace vt
