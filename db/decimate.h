#pragma once
/// Min/max decimation for plots: the interior samples are cut into
/// (max_points - 2) / 2 equal buckets and each bucket keeps its minimum and its
/// maximum sample, in time order (one point when they coincide); the first and
/// last samples are always kept so the plotted time span is exact. Every spike
/// and every stretch of saturation survives, unlike plain striding or
/// averaging. A series of at most max_points samples is kept whole.
#include <cstddef>
#include <span>
#include <vector>

namespace db {

/// Streaming form: feed the samples in order, in chunks of any size, so a
/// stored channel is decimated without holding it whole in memory.
class MinMaxDecimator {
 public:
  MinMaxDecimator(size_t samples, size_t max_points);
  void Add(std::span<const double> chunk);
  /// After all `samples` were added: the indices kept (ascending) and their values.
  const std::vector<size_t>& indices() const { return indices_; }
  const std::vector<double>& values() const { return values_; }
  void Finish();

 private:
  void Keep(size_t i, double v);
  void FlushBucket();
  size_t BucketEnd(size_t b) const { return 1 + (b + 1) * (n_ - 2) / buckets_; }

  size_t n_;
  size_t buckets_{0};
  bool keep_all_;
  size_t next_{0};    // index of the next sample to arrive
  size_t bucket_{0};  // current bucket of interior samples
  bool have_{false};  // the current bucket has samples
  size_t lo_{0}, hi_{0};
  double lo_v_{0}, hi_v_{0};
  std::vector<size_t> indices_;
  std::vector<double> values_;
};

}  // namespace db
