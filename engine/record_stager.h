#pragma once
/// Writes a record's samples through a staging block: eight samples of every
/// channel (one 64-byte cache line each) are collected in a small block that
/// stays in L1, and each full line is then written to the record at once with
/// non-temporal stores. A plain store into a record line first reads the line
/// from memory (a 300 s record, 9.8 MB, does not stay in cache); a streamed
/// whole line is written without that read.
/// Where the stores cannot stream (no SSE2, a record not 16-byte aligned) the
/// lines are copied with plain stores. Finish() writes a partial last line and
/// orders the streamed stores before the record is handed on.
#include <cstddef>
#include <cstdint>

#include "record.h"
#include "types.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace vt {

class RecordStager {
 public:
  static constexpr int kLine = 8;  ///< doubles per cache line

  /// `first` is channel 0 of the first sample to write; channel c of the same
  /// sample is c * stride doubles further.
  RecordStager(double* first, size_t stride) : next_(first), stride_(stride) {
#if defined(__SSE2__)
    stream_ = reinterpret_cast<std::uintptr_t>(first) % 16 == 0 && stride % 2 == 0;
#endif
  }

  void Put(Channel c, double v) { stage_[c][slot_] = v; }
  void Put(Channel first, const Vec3& v) {
    for (int a = 0; a < 3; ++a) stage_[first + a][slot_] = v(a);
  }
  /// The current sample is complete.
  void EndSample() {
    if (++slot_ == kLine) {
      WriteLines();
      next_ += kLine;
      slot_ = 0;
    }
  }
  /// Writes from `first` on again (a chunk that was handed on is reused); nothing may be staged.
  void Restart(double* first) { next_ = first; }
  /// Writes what is staged of a last, partial line.
  void Finish() {
    for (int c = 0; c < kChannelCount; ++c) {
      for (int s = 0; s < slot_; ++s) next_[static_cast<size_t>(c) * stride_ + static_cast<size_t>(s)] = stage_[c][s];
    }
    slot_ = 0;
#if defined(__SSE2__)
    _mm_sfence();
#endif
  }

 private:
  void WriteLines() {
    for (int c = 0; c < kChannelCount; ++c) {
      double* to = next_ + static_cast<size_t>(c) * stride_;
#if defined(__SSE2__)
      if (stream_) {
        for (int s = 0; s < kLine; s += 2) _mm_stream_pd(to + s, _mm_load_pd(&stage_[c][s]));
        continue;
      }
#endif
      for (int s = 0; s < kLine; ++s) to[s] = stage_[c][s];
    }
  }

  alignas(64) double stage_[kChannelCount][kLine];
  double* next_;
  size_t stride_;
  int slot_{0};
  bool stream_{false};
};

}  // namespace vt
