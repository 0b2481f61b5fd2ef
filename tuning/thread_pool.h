#pragma once
/// A fixed pool of worker threads for the scenarios of one candidate. The
/// calling thread works too, so `threads` cores are busy in all. Results are
/// written by index, never in completion order, so what a caller computes from
/// them does not depend on the number of threads.
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace vt {

class ThreadPool {
 public:
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  /// Calls fn(0..n-1), spread over the pool; returns when all are done and
  /// rethrows the first exception (by index) any call threw. Not reentrant.
  void Run(size_t n, const std::function<void(size_t)>& fn);

 private:
  void WorkerLoop();
  /// Takes and runs items until none is left.
  void Drain();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(size_t)>* fn_{nullptr};
  size_t n_{0}, next_{0}, finished_{0};
  unsigned long generation_{0};
  bool stop_{false};
  std::vector<std::exception_ptr> errors_;
};

}  // namespace vt
