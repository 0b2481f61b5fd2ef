// The MPI work queue's costs (docs/scale.md), one program with its own main:
//
//   mpirun -np 2 build/bench/mpi_figure messages [N]
//     a task message's one-way time (ping-pong of its bytes, N round trips),
//     the same for an answer, and the round trip of an empty task through
//     tune --mpi's own coordinator and worker (a one-step scenario), with rank
//     0's CPU time per task;
//   build/bench/mpi_figure job [EVALS] [ALGORITHM]          (local, 2 threads)
//   mpirun -np 3 build/bench/mpi_figure job [EVALS] [ALGORITHM] --mpi
//     a tlc job on paper-case1 + paper-case2 (300 s each, metrics only): wall
//     time per evaluation and the searching process's CPU time per evaluation.
// bench/mpi_figure.sh runs them all and prints the overhead ratio.
#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <ctime>
#include <string>

#include "engine/controller_registry.h"
#include "engine/scenario.h"
#include "server/mpi/mpi_job.h"
#include "server/mpi/wire.h"
#include "tuning/tuner.h"

namespace {

double Now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

/// CPU time of the whole process (every thread), or of the calling thread.
double CpuSeconds(clockid_t clock = CLOCK_PROCESS_CPUTIME_ID) {
  timespec t{};
  clock_gettime(clock, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

vt::ParamMap TlcDefaults() {
  return vt::ParamValues::Resolve(vt::FindController("tlc").schema, {}).values();
}

/// Microseconds per one-way trip of `bytes` between ranks 0 and 1 (blocking MPI, N round trips).
double PingPong(int rank, std::vector<unsigned char> bytes, int n) {
  MPI_Barrier(MPI_COMM_WORLD);
  const double t0 = Now();
  for (int i = 0; i < n; ++i) {
    if (rank == 0) {
      MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, 1, 9, MPI_COMM_WORLD);
      MPI_Recv(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, 1, 9, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    } else if (rank == 1) {
      MPI_Recv(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, 0, 9, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, 0, 9, MPI_COMM_WORLD);
    }
  }
  return (Now() - t0) / n / 2 * 1e6;
}

/// Rank 0's busy time per task when answers wait in line (as with many
/// workers): rank 1 has sent n answers; rank 0 takes each (probe, receive,
/// decode) and sends a new task for it (encode, send). Microseconds per task.
double Busy(int rank, int n, const vt::ParamMap& params, const std::vector<unsigned char>& answer) {
  std::vector<MPI_Request> requests(static_cast<size_t>(n));
  std::vector<std::vector<unsigned char>> tasks(static_cast<size_t>(n));
  if (rank == 1) {
    for (int i = 0; i < n; ++i)
      MPI_Isend(answer.data(), static_cast<int>(answer.size()), MPI_BYTE, 0, 8, MPI_COMM_WORLD, &requests[i]);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  double us = 0.0;
  if (rank == 0) {
    const double t0 = Now();
    for (int i = 0; i < n; ++i) {
      MPI_Status status;
      MPI_Probe(1, 8, MPI_COMM_WORLD, &status);
      int count = 0;
      MPI_Get_count(&status, MPI_BYTE, &count);
      std::vector<unsigned char> bytes(static_cast<size_t>(count));
      MPI_Recv(bytes.data(), count, MPI_BYTE, 1, 8, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      (void)vt::DecodeAnswer(bytes);
      tasks[i] = vt::EncodeTask({static_cast<uint64_t>(i), 0, false, params});
      MPI_Isend(tasks[i].data(), static_cast<int>(tasks[i].size()), MPI_BYTE, 1, 7, MPI_COMM_WORLD, &requests[i]);
    }
    us = (Now() - t0) / n * 1e6;
  } else if (rank == 1) {
    std::vector<unsigned char> sink(4096);
    for (int i = 0; i < n; ++i) MPI_Recv(sink.data(), 4096, MPI_BYTE, 0, 7, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  }
  if (rank <= 1) MPI_Waitall(n, requests.data(), MPI_STATUSES_IGNORE);
  return us;
}

int Messages(int n) {
  vt::MpiJob mpi;
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const std::vector<unsigned char> task = vt::EncodeTask({1, 0, false, TlcDefaults()});
  const std::vector<unsigned char> answer = vt::EncodeAnswer({});
  // What rank 0 does per task besides MPI: encode the task, decode its answer.
  const vt::ParamMap defaults = TlcDefaults();
  double t0 = Now();
  size_t sink = 0;
  for (int i = 0; i < n; ++i) sink += vt::EncodeTask({static_cast<uint64_t>(i), 0, false, defaults}).size();
  const double encode_us = (Now() - t0) / n * 1e6;
  t0 = Now();
  for (int i = 0; i < n; ++i) sink += static_cast<size_t>(vt::DecodeAnswer(answer).outcome.metrics.steps);
  const double decode_us = (Now() - t0) / n * 1e6;
  const double busy_us = Busy(rank, n, defaults, answer);
  const double task_us = PingPong(rank, task, n);
  const double answer_us = PingPong(rank, answer, n);
  if (!mpi.coordinator()) return mpi.Serve();

  vt::TuningSpec spec;
  spec.controller = "tlc";
  vt::Scenario one = vt::FindScenario("paper-case1");
  one.T = one.h;  // one step: the task's round trip with next to no simulation
  spec.scenarios = {one};
  vt::TaskEvaluator& queue = mpi.Coordinate(spec);
  vt::LocalEvaluator here(spec.controller, spec.scenarios, spec.objective, 1);
  const vt::ParamMap params = TlcDefaults();
  const std::vector<vt::ScenarioTask> batch(64, vt::ScenarioTask{&params, 0});
  const std::atomic<bool> no{false};
  const int rounds = std::max(1, n / 64);
  t0 = Now();
  double c0 = CpuSeconds(CLOCK_THREAD_CPUTIME_ID);
  for (int i = 0; i < rounds; ++i) queue.Run(batch, false, no);
  const double queue_us = (Now() - t0) / (rounds * 64.0) * 1e6;
  const double cpu_us = (CpuSeconds(CLOCK_THREAD_CPUTIME_ID) - c0) / (rounds * 64.0) * 1e6;
  t0 = Now();
  for (int i = 0; i < rounds; ++i) here.Run(batch, false, no);
  const double step_us = (Now() - t0) / (rounds * 64.0) * 1e6;
  std::printf(
      "{\"task_bytes\": %zu, \"task_one_way_us\": %.2f, \"answer_bytes\": %zu, \"answer_one_way_us\": %.2f, "
      "\"one_step_task_local_us\": %.2f, \"one_step_task_queue_us\": %.2f, \"coordinator_cpu_us_per_task\": %.2f, "
      "\"encode_task_us\": %.2f, \"decode_answer_us\": %.2f, \"coordinator_busy_us_per_task\": %.2f, "
      "\"workers\": 1, \"tasks\": %d}\n",
      task.size(), task_us, answer.size(), answer_us, step_us, queue_us, cpu_us, encode_us, decode_us, busy_us,
      rounds * 64);
  if (sink == 0) std::printf("\n");
  return 0;
}

int Job(long evals, const std::string& algorithm, bool use_mpi) {
  std::optional<vt::MpiJob> mpi;
  if (use_mpi) {
    mpi.emplace();
    if (!mpi->coordinator()) {
      // A worker's CPU time from MPI_Init's end, idle waits included: what the job cost on this rank.
      const double c0 = CpuSeconds();
      const int rc = mpi->Serve();
      std::printf("{\"mode\": \"worker\", \"process_cpu_s\": %.4f}\n", CpuSeconds() - c0);
      return rc;
    }
  }
  vt::TuningSpec spec;
  spec.controller = "tlc";
  spec.scenarios = {vt::FindScenario("paper-case1"), vt::FindScenario("paper-case2")};
  spec.algorithm = vt::ParseAlgorithm(algorithm, "algorithm");
  spec.max_evals = evals;
  spec.threads = 2;
  spec.keep_runs = vt::KeepRuns::kNone;
  const vt::ResolvedTuning tuning = vt::ResolveTuning(spec);
  vt::TuneControl control;
  if (mpi) control.evaluator = &mpi->Coordinate(spec);
  const double t0 = Now(), c0 = CpuSeconds(), m0 = CpuSeconds(CLOCK_THREAD_CPUTIME_ID);
  const vt::TuningResult r = vt::RunTuning(tuning, control);
  const double wall = Now() - t0, cpu = CpuSeconds() - c0, main_cpu = CpuSeconds(CLOCK_THREAD_CPUTIME_ID) - m0;
  const double n = static_cast<double>(r.evaluations + 1);  // the baseline is one more evaluation
  std::printf(
      "{\"mode\": \"%s\", \"algorithm\": \"%s\", \"evaluations\": %ld, \"wall_s\": %.3f, \"wall_ms_per_eval\": %.2f, "
      "\"process_cpu_ms_per_eval\": %.3f, \"main_thread_cpu_ms_per_eval\": %.3f, \"best\": %.17g, \"n\": %.0f}\n",
      mpi ? "mpi" : "local", algorithm.c_str(), r.evaluations, wall, wall / n * 1e3, cpu / n * 1e3, main_cpu / n * 1e3,
      r.best ? r.best->objective : 0.0, n);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "messages") return Messages(argc > 2 ? std::atoi(argv[2]) : 20000);
  if (mode == "job") {
    long evals = 40;
    std::string algorithm = "auto";
    bool use_mpi = false;
    int positional = 0;
    for (int i = 2; i < argc; ++i) {
      if (std::strcmp(argv[i], "--mpi") == 0) use_mpi = true;
      else if (positional++ == 0) evals = std::atol(argv[i]);
      else algorithm = argv[i];
    }
    return Job(evals, algorithm, use_mpi);
  }
  std::fprintf(stderr, "usage: mpi_figure messages [N] | job [EVALS] [ALGORITHM] [--mpi]\n");
  return 2;
}
