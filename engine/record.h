#pragma once
/// The run's time series in structure-of-arrays form: every channel a
/// contiguous array, all of them in one block from the thread's record pool
/// (record_pool.h), sized before the step loop so recording never allocates.
/// The channels are staggered by one cache line modulo the page size: arrays
/// at the same page offset would map to the same L1 set and evict each other
/// when a sample writes all 41 of them.
#include <array>
#include <span>
#include <string_view>

#include "record_pool.h"

namespace vt {

/// Every recorded channel (the plots and metrics read these). Vector quantities are per axis 1..3.
enum Channel : int {
  kT,
  kX, kY, kPsi,              // eta
  kXd, kYd, kPsid,           // eta_d (true reference)
  kXf, kYf, kPsif,           // eta_d* (the controller's filtered reference)
  kU, kV, kR,                // nu
  kUc, kVc, kRc,             // nu* (velocity command)
  kTauO1, kTauO2, kTauO3,    // tau_o (commanded)
  kTau1, kTau2, kTau3,       // tau (applied)
  kD1, kD2, kD3,             // true disturbance M^-1 b (acceleration)
  kDhat1, kDhat2, kDhat3,    // its estimate
  kXi1, kXi2, kXi3,          // true unmodeled dynamics theta F1 (acceleration)
  kXihat1, kXihat2, kXihat3, // its estimate
  kZeta1, kZeta2, kZeta3,    // auxiliary system state
  kPhiHat,                   // NN weight-norm estimate
  kOmegaHat1, kOmegaHat2, kOmegaHat3,  // robust gain
  kChannelCount
};

/// Names as used by the API, CSV headers and storage ("t", "x", "tau1", ...).
const std::array<std::string_view, kChannelCount>& ChannelNames();

class Record {
 public:
  Record() = default;
  Record(Record&&) noexcept = default;
  Record& operator=(Record&&) noexcept = default;
  /// A deep copy (its own block).
  Record(const Record& other);
  Record& operator=(const Record& other);

  /// Room for n samples per channel, samples = n. The values are unspecified
  /// until written (a reused block keeps an earlier run's): the simulator
  /// writes every channel of every sample it keeps.
  void Allocate(size_t n);
  /// Keeps the first n <= samples samples (a run that ended early).
  void Truncate(size_t n);

  std::span<const double> operator[](Channel c) const { return {data(c), samples}; }
  std::span<double> Mutable(Channel c) { return {data(c), samples}; }
  /// Doubles between the starts of two consecutive channels.
  size_t stride() const { return stride_; }

  size_t samples{0};

 private:
  double* data(Channel c) const { return buffer_.data() + static_cast<size_t>(c) * stride_; }

  PooledBuffer buffer_;
  size_t stride_{0};
};

/// The channel stride for n samples: n rounded up to whole pages, plus one
/// cache line, so channel c starts at c cache lines past a page boundary
/// (41 channels, 64 lines per page: no two share an L1 set). Small records,
/// under a page per channel, are packed at cache-line granularity.
size_t RecordStride(size_t n);

}  // namespace vt
