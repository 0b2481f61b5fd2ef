#include "step_recorder.h"

namespace vt {
namespace {

size_t RecordSamples(long steps, size_t every, bool sink) {
  const size_t samples = static_cast<size_t>(steps) / every + 1;
  return sink && samples > kRecordChunkSamples ? kRecordChunkSamples : samples;
}

Record& Sized(Record& record, bool on, long steps, size_t every, RecordSink* sink) {
  if (on) record.Allocate(RecordSamples(steps, every, sink != nullptr));
  return record;
}

}  // namespace

size_t RecordBytes(long steps, bool on, int every, bool sink) {
  if (!on) return 0;
  return RecordStride(RecordSamples(steps, static_cast<size_t>(every), sink)) * kChannelCount * sizeof(double);
}

StepRecorder::StepRecorder(Record& record, bool on, long steps, int every, RecordSink* sink)
    : record_(Sized(record, on, steps, static_cast<size_t>(every), sink)),
      on_(on),
      every_(static_cast<size_t>(every)),
      sink_(sink),
      chunk_(on && sink != nullptr ? record_.samples : 0),
      stager_(record.Mutable(kT).data(), record.stride()) {}

void StepRecorder::HandOnChunk() {
  // kRecordChunkSamples is a multiple of the stager's line, so every line of
  // the chunk is written; Finish's fence orders them before the sink reads.
  stager_.Finish();
  sink_->Write(record_, in_record_);
  stager_.Restart(record_.Mutable(kT).data());
  in_record_ = 0;
}

void StepRecorder::Finish() {
  if (!on_) return;
  stager_.Finish();
  if (sink_ != nullptr) {
    if (in_record_ > 0) sink_->Write(record_, in_record_);
    record_ = Record();  // the chunk's block back to the pool: the sink has every sample
    return;
  }
  record_.Truncate(in_record_);
}

}  // namespace vt
