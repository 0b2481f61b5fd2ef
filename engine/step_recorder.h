#pragma once
/// The simulator's recording: what one kept sample holds (StepSample) and
/// where it goes (StepRecorder). Samples are written through a RecordStager
/// into the run's Record, either the whole run (sized before the step loop)
/// or one chunk that is handed to a RecordSink whenever it is full and then
/// reused. Nothing here allocates after the constructor.
#include <cstddef>

#include "record.h"
#include "record_sink.h"
#include "record_stager.h"
#include "types.h"

namespace vt {

/// Every recorded quantity of one sample (the channels of record.h).
struct StepSample {
  double t{0.0};
  Vec3 eta, eta_d, eta_d_filtered, nu, nu_command;
  Vec3 tau_o, tau;
  Vec3 disturbance, disturbance_estimate;
  Vec3 unmodeled, unmodeled_estimate;
  Vec3 zeta;
  double phi_hat{0.0};
  Vec3 omega_hat;
};

/// The bytes of record StepRecorder allocates for a run of `steps` steps
/// (0 when nothing is recorded): the whole record, or one chunk with a sink.
size_t RecordBytes(long steps, bool on, int every, bool sink);

class StepRecorder {
 public:
  /// Records every `every`-th of the run's steps + 1 samples into `record`:
  /// all of them, or, with a sink, a chunk at a time (the record then holds
  /// nothing once Finish() returned). `on`: false records nothing.
  StepRecorder(Record& record, bool on, long steps, int every, RecordSink* sink);

  /// Whether step k's sample is kept.
  bool Due(long k) const { return on_ && static_cast<size_t>(k) % every_ == 0; }
  void Put(const StepSample& s) {
    RecordStager& w = stager_;
    w.Put(kT, s.t);
    w.Put(kX, s.eta);
    w.Put(kXd, s.eta_d);
    w.Put(kXf, s.eta_d_filtered);
    w.Put(kU, s.nu);
    w.Put(kUc, s.nu_command);
    w.Put(kTauO1, s.tau_o);
    w.Put(kTau1, s.tau);
    w.Put(kD1, s.disturbance);
    w.Put(kDhat1, s.disturbance_estimate);
    w.Put(kXi1, s.unmodeled);
    w.Put(kXihat1, s.unmodeled_estimate);
    w.Put(kZeta1, s.zeta);
    w.Put(kPhiHat, s.phi_hat);
    w.Put(kOmegaHat1, s.omega_hat);
    w.EndSample();
    if (++in_record_ == chunk_) HandOnChunk();
  }
  /// Writes what is staged and the last chunk; the record keeps the samples written.
  void Finish();

 private:
  Record& record_;
  const bool on_;
  const size_t every_;
  /// The chunk is full: it goes to the sink, and the next sample is written at its start.
  void HandOnChunk();

  RecordSink* const sink_;
  size_t chunk_{0};      ///< samples per chunk with a sink; 0 (never reached) without
  size_t in_record_{0};  ///< samples in the record (in the chunk, with a sink)
  RecordStager stager_;
};

}  // namespace vt
