#include "server/mpi/wire.h"

#include <bit>
#include <cstring>
#include <string>

namespace vt {
namespace {

// A field added to Metrics must be added to the answer too; this stops the
// build when its size changes (8 axes, then settle_time, steps, wall_ms,
// diverged padded to 8 bytes, diverged_at).
static_assert(sizeof(Metrics) == sizeof(Axis3) * 8 + 5 * 8, "Metrics changed: update EncodeAnswer and DecodeAnswer");

class Writer {
 public:
  void U8(uint8_t v) { out_.push_back(v); }
  void U32(uint32_t v) { Le(v, 4); }
  void U64(uint64_t v) { Le(v, 8); }
  void F64(double v) { U64(std::bit_cast<uint64_t>(v)); }
  void Text(const std::string& s) {
    U32(static_cast<uint32_t>(s.size()));
    out_.insert(out_.end(), s.begin(), s.end());
  }
  void Axes(const Axis3& a) {
    for (double v : a) F64(v);
  }
  std::vector<unsigned char> Take() { return std::move(out_); }

 private:
  void Le(uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) out_.push_back(static_cast<unsigned char>(v >> (8 * i)));
  }
  std::vector<unsigned char> out_;
};

class Reader {
 public:
  explicit Reader(const std::vector<unsigned char>& in) : in_(in) {}
  uint8_t U8() { return static_cast<uint8_t>(Le(1)); }
  uint32_t U32() { return static_cast<uint32_t>(Le(4)); }
  uint64_t U64() { return Le(8); }
  double F64() { return std::bit_cast<double>(U64()); }
  bool Bool() {
    const uint8_t v = U8();
    if (v > 1) throw WireError("wire: a flag is neither 0 nor 1");
    return v == 1;
  }
  std::string Text() {
    const uint32_t n = U32();
    Need(n);
    std::string s(reinterpret_cast<const char*>(in_.data() + at_), n);
    at_ += n;
    return s;
  }
  void Axes(Axis3& a) {
    for (double& v : a) v = F64();
  }
  /// A count of items of at least `item_bytes` each, checked against the bytes left.
  uint64_t Count(uint64_t n, size_t item_bytes) {
    if (item_bytes > 0 && n > (in_.size() - at_) / item_bytes) throw WireError("wire: a count exceeds the message");
    return n;
  }
  void End() const {
    if (at_ != in_.size()) throw WireError("wire: bytes after the message");
  }

 private:
  void Need(size_t n) const {
    if (n > in_.size() - at_) throw WireError("wire: message cut short");
  }
  uint64_t Le(int bytes) {
    Need(static_cast<size_t>(bytes));
    uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v |= static_cast<uint64_t>(in_[at_ + i]) << (8 * i);
    at_ += static_cast<size_t>(bytes);
    return v;
  }
  const std::vector<unsigned char>& in_;
  size_t at_{0};
};

}  // namespace

std::vector<unsigned char> EncodeTask(const WireTask& task) {
  Writer w;
  w.U64(task.id);
  w.U64(task.scenario);
  w.U8(task.keep_records ? 1 : 0);
  w.U32(static_cast<uint32_t>(task.params.size()));
  for (const auto& [name, value] : task.params) {
    w.Text(name);
    w.F64(value);
  }
  return w.Take();
}

WireTask DecodeTask(const std::vector<unsigned char>& bytes) {
  Reader r(bytes);
  WireTask t;
  t.id = r.U64();
  t.scenario = r.U64();
  t.keep_records = r.Bool();
  const uint64_t n = r.Count(r.U32(), 4 + 8);
  for (uint64_t i = 0; i < n; ++i) {
    std::string name = r.Text();
    t.params[std::move(name)] = r.F64();
  }
  r.End();
  return t;
}

std::vector<unsigned char> EncodeAnswer(const WireAnswer& a) {
  Writer w;
  w.U64(a.id);
  w.U8(static_cast<uint8_t>(a.status));
  if (a.status == WireAnswer::Status::kError) {
    w.Text(a.error);
  } else {
    const Metrics& m = a.outcome.metrics;
    w.F64(a.outcome.cost);
    for (const Axis3* axes : {&m.itae, &m.itae_vs_filtered, &m.iae, &m.ise, &m.max_error_after_settle,
                              &m.control_energy, &m.total_variation, &m.saturated_fraction})
      w.Axes(*axes);
    w.F64(m.settle_time);
    w.U64(static_cast<uint64_t>(m.steps));
    w.F64(m.wall_ms);
    w.U8(m.diverged ? 1 : 0);
    w.F64(m.diverged_at);
    // The record: no channels when it was not kept, else every channel's samples.
    const Record& rec = a.outcome.record;
    const bool kept = rec.samples > 0;
    w.U32(kept ? static_cast<uint32_t>(kChannelCount) : 0u);
    w.U64(rec.samples);
    if (kept) {
      for (int c = 0; c < kChannelCount; ++c) {
        for (double v : rec[static_cast<Channel>(c)]) w.F64(v);
      }
    }
  }
  return w.Take();
}

WireAnswer DecodeAnswer(const std::vector<unsigned char>& bytes) {
  Reader r(bytes);
  WireAnswer a;
  a.id = r.U64();
  const uint8_t status = r.U8();
  if (status > 1) throw WireError("wire: unknown answer status");
  a.status = static_cast<WireAnswer::Status>(status);
  if (a.status == WireAnswer::Status::kError) {
    a.error = r.Text();
  } else {
    Metrics& m = a.outcome.metrics;
    a.outcome.cost = r.F64();
    for (Axis3* axes : {&m.itae, &m.itae_vs_filtered, &m.iae, &m.ise, &m.max_error_after_settle, &m.control_energy,
                        &m.total_variation, &m.saturated_fraction})
      r.Axes(*axes);
    m.settle_time = r.F64();
    m.steps = static_cast<long>(r.U64());
    m.wall_ms = r.F64();
    m.diverged = r.Bool();
    m.diverged_at = r.F64();
    const uint32_t channels = r.U32();
    const uint64_t samples = r.U64();
    if (channels != 0 && channels != static_cast<uint32_t>(kChannelCount)) {
      throw WireError("wire: a record has " + std::to_string(kChannelCount) + " channels or none");
    }
    if (channels == 0 && samples != 0) throw WireError("wire: samples without channels");
    if (channels != 0) {
      // Checked against the bytes left before anything is allocated.
      Record& rec = a.outcome.record;
      rec.Allocate(r.Count(samples, 8 * static_cast<size_t>(kChannelCount)));
      for (int c = 0; c < kChannelCount; ++c) {
        for (double& v : rec.Mutable(static_cast<Channel>(c))) v = r.F64();
      }
    }
  }
  r.End();
  return a;
}

}  // namespace vt
