#include "server/study/study_runner.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include "engine/controller_registry.h"

namespace vt {

std::vector<StudyRun> RunStudy(const std::vector<StudyJob>& jobs, const SimOptions& options, unsigned threads) {
  ValidateSimOptions(options);
  std::vector<std::unique_ptr<Controller>> controllers;
  std::vector<StudyRun> runs(jobs.size());
  for (size_t i = 0; i < jobs.size(); ++i) {
    ValidateScenario(jobs[i].scenario);
    controllers.push_back(MakeController(jobs[i].config, jobs[i].scenario));
    runs[i].scenario = jobs[i].scenario;
    runs[i].config = jobs[i].config;
  }

  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = std::min<unsigned>(threads, static_cast<unsigned>(std::max<size_t>(1, jobs.size())));
  std::atomic<size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto work = [&] {
    for (size_t i = next++; i < jobs.size(); i = next++) {
      try {
        SimOptions own = options;
        own.sink = jobs[i].sink;
        runs[i].result = Simulate(runs[i].scenario, *controllers[i], own);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> workers;
  for (unsigned w = 1; w < threads; ++w) workers.emplace_back(work);
  work();  // the calling thread is one of the workers
  for (std::thread& t : workers) t.join();
  if (failure) std::rethrow_exception(failure);
  return runs;
}

}  // namespace vt
