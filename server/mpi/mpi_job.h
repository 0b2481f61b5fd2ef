#pragma once
/// `vesseltune tune --mpi` under mpirun: rank 0 runs the search, owns the
/// database and prints the result; every other rank evaluates tasks from rank
/// 0's work queue.
///
/// Protocol (MPI_COMM_WORLD, errors returned, not fatal): rank 0 broadcasts
/// the spec's JSON once (an empty one tells the workers to leave: the job
/// never started); each worker builds the same JobScenarios from it. Rank 0
/// then sends task messages (wire.h: the candidate's parameters and the
/// scenario's index) to whichever worker answers, keeping kTasksInFlight per
/// worker so that a worker never waits for its next task, and places each
/// answer by its task's id, never by arrival, so the result is the one a
/// local run computes. At the end a stop message releases every worker.
///
/// A worker that dies: mpirun notices and ends the job, or, if a worker keeps
/// tasks unanswered for VESSELTUNE_MPI_TIMEOUT seconds (default 600) or an MPI
/// call fails, rank 0 throws EvaluatorLost (the job is left interrupted,
/// resumable with `tune --resume`) and aborts the MPI job on its way out.
/// Ranks that wait poll with short sleeps rather than spinning in MPI, so that
/// idle ranks leave the cores to the ones simulating.
#include <memory>

#include "tuning/task_evaluator.h"
#include "tuning/tuning_spec.h"

namespace vt {

inline constexpr int kTasksInFlight = 2;

class MpiJob {
 public:
  /// MPI_Init; ConfigError on --mpi when this binary was built without MPI
  /// or the job has a single rank.
  MpiJob();
  /// Rank 0 releases the workers (or, after a lost worker, aborts the MPI
  /// job); every rank finalizes.
  ~MpiJob();
  MpiJob(const MpiJob&) = delete;
  MpiJob& operator=(const MpiJob&) = delete;

  bool coordinator() const;
  /// Ranks >= 1: waits for the spec, evaluates tasks until released; the
  /// process's exit status.
  int Serve();
  /// Rank 0: the spec to every worker; the evaluator that hands them its tasks.
  TaskEvaluator& Coordinate(const TuningSpec& spec);

  struct State;

 private:
  std::unique_ptr<State> state_;
};

}  // namespace vt
