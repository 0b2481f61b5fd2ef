#include "server/mpi/mpi_job.h"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <thread>

#include "engine/config_error.h"
#include "server/codec/tuning_json.h"
#include "server/mpi/wire.h"

namespace vt {
namespace {

using Clock = std::chrono::steady_clock;

enum Tag : int { kTagTask = 1, kTagAnswer = 2, kTagStop = 3 };

void Check(int rc, const char* call) {
  if (rc == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(rc, text, &length);
  throw EvaluatorLost(std::string("MPI: ") + call + " failed: " + std::string(text, static_cast<size_t>(length)));
}

double TimeoutSeconds() {
  const char* v = std::getenv("VESSELTUNE_MPI_TIMEOUT");
  const double s = v ? std::atof(v) : 0.0;
  return s > 0.0 ? s : 600.0;
}

/// Waits for a message matching (source, tag) without spinning (Open MPI's
/// blocking calls poll a core at 100 %, and each probe of an oversubscribed
/// rank yields the processor, a system call): one more probe, then sleeps of
/// 1/8 of the time waited so far, between 50 us and 1 ms, so an answer waits
/// at most about 12 % of the time it took or 1 ms, and a waiting rank wakes
/// about 1,000 times a second at most. `give_up` is asked between probes;
/// true ends the wait with false.
template <class GiveUp>
bool Await(int source, int tag, MPI_Status& status, GiveUp give_up) {
  const auto start = Clock::now();
  for (int round = 0;; ++round) {
    int found = 0;
    Check(MPI_Iprobe(source, tag, MPI_COMM_WORLD, &found, &status), "MPI_Iprobe");
    if (found) return true;
    if (give_up()) return false;
    if (round < 1) continue;
    const auto waited = std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - start);
    std::this_thread::sleep_for(std::clamp(waited / 8, std::chrono::microseconds(50), std::chrono::microseconds(1000)));
  }
}

std::vector<unsigned char> Receive(const MPI_Status& probed) {
  int count = 0;
  Check(MPI_Get_count(&probed, MPI_BYTE, &count), "MPI_Get_count");
  std::vector<unsigned char> bytes(static_cast<size_t>(count));
  Check(MPI_Recv(bytes.data(), count, MPI_BYTE, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD,
                 MPI_STATUS_IGNORE),
        "MPI_Recv");
  return bytes;
}

/// Sends that return at once. A blocking MPI_Send may wait, polling a core,
/// until the receiver next calls into MPI, which a worker does only between
/// tasks; so the bytes are handed to MPI_Isend and kept here until MPI is done
/// with them (every probe and test moves them along).
class Outbox {
 public:
  void Send(std::vector<unsigned char> bytes, int to, int tag) {
    Collect();
    pending_.push_back({std::move(bytes), MPI_REQUEST_NULL});
    Pending& p = pending_.back();
    Check(MPI_Isend(p.bytes.data(), static_cast<int>(p.bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD, &p.request),
          "MPI_Isend");
  }
  /// Forgets the sends MPI has finished (in order: a later one waits for the first).
  void Collect() {
    while (!pending_.empty()) {
      int done = 0;
      Check(MPI_Test(&pending_.front().request, &done, MPI_STATUS_IGNORE), "MPI_Test");
      if (!done) return;
      pending_.pop_front();
    }
  }
  /// Waits for every send (their receivers are known to be listening).
  void Flush() {
    for (Pending& p : pending_) MPI_Wait(&p.request, MPI_STATUS_IGNORE);
    pending_.clear();
  }

 private:
  struct Pending {
    std::vector<unsigned char> bytes;
    MPI_Request request;
  };
  std::deque<Pending> pending_;  ///< a deque: adding one moves none of the others
};

/// Rank 0's side: the work queue.
class Coordinator final : public TaskEvaluator {
 public:
  Coordinator(int size, std::vector<std::string> names, Outbox& outbox)
      : names_(std::move(names)), workers_(static_cast<size_t>(size)), timeout_(TimeoutSeconds()), outbox_(outbox) {}

  std::vector<std::optional<ScenarioOutcome>> Run(const std::vector<ScenarioTask>& tasks, bool keep_records,
                                                  const std::atomic<bool>& cancel) override {
    if (lost_) throw EvaluatorLost(lost_message_);
    std::vector<std::optional<ScenarioOutcome>> out(tasks.size());
    std::vector<std::string> errors(tasks.size());
    const uint64_t base = next_id_;
    next_id_ += tasks.size();
    size_t next = 0, answered = 0;
    const auto send = [&](int worker) {
      const ScenarioTask& t = tasks[next];
      outbox_.Send(EncodeTask({base + next, t.scenario, keep_records, *t.params}), worker, kTagTask);
      ++next;
      if (workers_[worker].in_flight++ == 0) workers_[worker].since = Clock::now();
    };
    try {
      for (int round = 0; round < kTasksInFlight; ++round) {
        for (int w = 1; w < static_cast<int>(workers_.size()) && next < tasks.size(); ++w) {
          if (workers_[w].in_flight < kTasksInFlight && !cancel.load()) send(w);
        }
      }
      while (answered < next) {
        MPI_Status status;
        if (!Await(MPI_ANY_SOURCE, kTagAnswer, status, [&] { return cancel.load() || Overdue(); })) {
          // Cancelled: the tasks still out are abandoned (their answers, if
          // any come, are dropped by id); the job is ending.
          if (!cancel.load()) throw Lost();
          break;
        }
        const int w = status.MPI_SOURCE;
        WireAnswer a = DecodeAnswer(Receive(status));
        Worker& worker = workers_[w];
        --worker.in_flight;
        worker.since = Clock::now();
        if (a.id < base || a.id >= base + next) continue;  // a batch abandoned earlier
        const size_t k = a.id - base;
        ++answered;
        if (a.status == WireAnswer::Status::kError) {
          errors[k] = a.error.empty() ? "task failed" : a.error;
        } else {
          a.outcome.scenario = names_.at(tasks[k].scenario);
          out[k] = std::move(a.outcome);
        }
        if (next < tasks.size() && !cancel.load()) send(w);
      }
    } catch (const EvaluatorLost& e) {
      lost_ = true;
      lost_message_ = e.what();
      throw;
    } catch (const WireError& e) {
      lost_ = true;
      lost_message_ = std::string("MPI: a worker's answer is malformed (") + e.what() + ")";
      throw EvaluatorLost(lost_message_);
    }
    for (const std::string& e : errors) {
      if (!e.empty()) throw std::runtime_error(e);  // the first by index, as the local threads rethrow
    }
    return out;
  }

  bool lost() const { return lost_; }

 private:
  struct Worker {
    int in_flight{0};
    Clock::time_point since{};  ///< last answer, or the send that made it busy
  };

  bool Overdue() {
    // Asked between probes; the workers are looked at every 64th.
    if (++probes_ % 64 != 0) return false;
    const auto now = Clock::now();
    for (size_t w = 1; w < workers_.size(); ++w) {
      if (workers_[w].in_flight > 0 && std::chrono::duration<double>(now - workers_[w].since).count() > timeout_) {
        overdue_ = static_cast<int>(w);
        return true;
      }
    }
    return false;
  }

  EvaluatorLost Lost() const {
    return EvaluatorLost("MPI: worker rank " + std::to_string(overdue_) + " has not answered for " +
                         std::to_string(static_cast<long>(timeout_)) + " s (VESSELTUNE_MPI_TIMEOUT)");
  }

  std::vector<std::string> names_;  ///< JobScenarios' names, by index
  std::vector<Worker> workers_;     ///< by rank; 0 is this one
  double timeout_;
  Outbox& outbox_;
  uint64_t next_id_{0};
  unsigned long probes_{0};
  int overdue_{0};
  bool lost_{false};
  std::string lost_message_;
};

}  // namespace

struct MpiJob::State {
  int rank{0}, size{1};
  bool spec_sent{false};
  Outbox outbox;  ///< destroyed after MPI_Finalize: no buffer goes while MPI may still read it
  std::unique_ptr<Coordinator> coordinator;
};

MpiJob::MpiJob() : state_(std::make_unique<State>()) {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized) MPI_Init(nullptr, nullptr);
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  MPI_Comm_rank(MPI_COMM_WORLD, &state_->rank);
  MPI_Comm_size(MPI_COMM_WORLD, &state_->size);
  if (state_->size < 2) {
    MPI_Finalize();
    throw ConfigError("--mpi", "needs at least 2 ranks (mpirun -np N with N >= 2): rank 0 searches, the others simulate");
  }
}

MpiJob::~MpiJob() {
  if (state_->rank == 0) {
    if (!state_->spec_sent) {
      unsigned long long none = 0;  // the job never started: the workers leave
      MPI_Bcast(&none, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
    } else if (state_->coordinator && state_->coordinator->lost()) {
      std::fflush(nullptr);
      std::cout.flush();
      MPI_Abort(MPI_COMM_WORLD, 1);  // a worker is gone or hung: finalizing would wait for it
    } else {
      try {
        for (int w = 1; w < state_->size; ++w) state_->outbox.Send({}, w, kTagStop);
      } catch (const EvaluatorLost&) {  // finalizing still ends this rank's part
      }
      state_->outbox.Flush();
    }
  }
  MPI_Finalize();
}

bool MpiJob::coordinator() const { return state_->rank == 0; }

TaskEvaluator& MpiJob::Coordinate(const TuningSpec& spec) {
  const std::string text = TuningSpecToJson(spec).dump();
  unsigned long long length = text.size();
  Check(MPI_Bcast(&length, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD), "MPI_Bcast");
  state_->spec_sent = true;
  Check(MPI_Bcast(const_cast<char*>(text.data()), static_cast<int>(length), MPI_CHAR, 0, MPI_COMM_WORLD),
        "MPI_Bcast");
  std::vector<std::string> names;
  for (const Scenario& s : JobScenarios(spec)) names.push_back(s.name);
  state_->coordinator = std::make_unique<Coordinator>(state_->size, std::move(names), state_->outbox);
  return *state_->coordinator;
}

int MpiJob::Serve() {
  const std::string me = "vesseltune (MPI rank " + std::to_string(state_->rank) + "): ";
  try {
    unsigned long long length = 0;
    Check(MPI_Bcast(&length, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD), "MPI_Bcast");
    if (length == 0) return 0;  // rank 0 stopped before the job started (and says why)
    std::string text(length, '\0');
    Check(MPI_Bcast(text.data(), static_cast<int>(length), MPI_CHAR, 0, MPI_COMM_WORLD), "MPI_Bcast");
    // Rank 0 sends the spec as TuningSpecToJson prints it: only unchanged
    // built-ins by name, every other scenario complete.
    const TuningSpec spec = TuningSpecFromJson(nlohmann::json::parse(text), ScenarioCatalog());
    const std::vector<Scenario> scenarios = JobScenarios(spec);
    for (;;) {
      MPI_Status status;
      int stop = 0;
      // A stop overtakes the tasks still queued: they belong to a job that is ending.
      Check(MPI_Iprobe(0, kTagStop, MPI_COMM_WORLD, &stop, &status), "MPI_Iprobe");
      if (stop) {
        Receive(status);
        state_->outbox.Flush();  // rank 0 has had every answer it waited for
        return 0;
      }
      Await(0, MPI_ANY_TAG, status, [] { return false; });
      if (status.MPI_TAG != kTagTask) continue;  // the stop: taken at the top
      const WireTask task = DecodeTask(Receive(status));
      WireAnswer answer;
      answer.id = task.id;
      try {
        if (task.scenario >= scenarios.size()) throw WireError("wire: no scenario " + std::to_string(task.scenario));
        answer.outcome = *RunScenarioTask(spec.controller, scenarios[task.scenario], spec.objective, task.params,
                                          task.keep_records, nullptr);
      } catch (const std::exception& e) {
        answer.status = WireAnswer::Status::kError;
        answer.error = e.what();
      }
      state_->outbox.Send(EncodeAnswer(answer), 0, kTagAnswer);  // and on to the next task at once
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s%s\n", me.c_str(), e.what());
    MPI_Abort(MPI_COMM_WORLD, 1);
    return 1;
  }
}

}  // namespace vt
