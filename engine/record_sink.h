#pragma once
/// Where a run's record goes when it is not kept whole in memory: the
/// simulator hands over every kRecordChunkSamples kept samples (and the rest
/// at the end), so a run's record memory is one chunk, whatever the run's
/// length. A chunk is as long as a stored series block (db/series_codec.h), so
/// each channel of a chunk is encoded as one block.
#include <cstddef>

#include "record.h"

namespace vt {

inline constexpr size_t kRecordChunkSamples = 8192;

class RecordSink {
 public:
  virtual ~RecordSink() = default;
  /// Samples [0, samples) of every channel of `chunk` are the next samples of
  /// the run; samples == kRecordChunkSamples except for the last call. Called
  /// from the step loop: it must not keep references into `chunk`.
  virtual void Write(const Record& chunk, size_t samples) = 0;
};

}  // namespace vt
