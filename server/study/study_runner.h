#pragma once
/// Runs a list of (scenario, controller) jobs on worker threads and returns,
/// in job order, what each run was and what came out: the unit that compare,
/// reproduce and a run store all consume. Every run owns its controller, so
/// results are bit-identical to running the jobs one after another.
#include <vector>

#include "engine/controller.h"
#include "engine/scenario.h"
#include "engine/simulator.h"

namespace vt {

struct StudyJob {
  Scenario scenario;
  ControllerConfig config;
  RecordSink* sink{nullptr};  ///< non-null: this run's record goes there (SimOptions::sink)
};

struct StudyRun {
  Scenario scenario;
  ControllerConfig config;
  SimResult result;
};

/// Validates every job first (ConfigError from the first bad one, before
/// anything runs), then runs them on up to `threads` workers (0: one per
/// hardware thread). An exception inside a run is rethrown after all workers stop.
std::vector<StudyRun> RunStudy(const std::vector<StudyJob>& jobs, const SimOptions& options, unsigned threads = 0);

}  // namespace vt
