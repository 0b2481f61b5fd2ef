#include "decimate.h"

#include <algorithm>

namespace db {

MinMaxDecimator::MinMaxDecimator(size_t samples, size_t max_points)
    : n_(samples), keep_all_(samples <= std::max<size_t>(max_points, 2)) {
  if (!keep_all_) buckets_ = (std::max<size_t>(max_points, 2) - 2) / 2;
  const size_t kept = keep_all_ ? n_ : 2 + 2 * buckets_;
  indices_.reserve(kept);
  values_.reserve(kept);
}

void MinMaxDecimator::Keep(size_t i, double v) {
  indices_.push_back(i);
  values_.push_back(v);
}

void MinMaxDecimator::FlushBucket() {
  if (!have_) return;
  if (lo_ < hi_) {
    Keep(lo_, lo_v_);
    Keep(hi_, hi_v_);
  } else {
    Keep(hi_, hi_v_);
    if (lo_ != hi_) Keep(lo_, lo_v_);
  }
  have_ = false;
}

void MinMaxDecimator::Add(std::span<const double> chunk) {
  for (const double v : chunk) {
    const size_t i = next_++;
    if (keep_all_ || i == 0) {
      Keep(i, v);
      continue;
    }
    if (i == n_ - 1) {
      FlushBucket();
      Keep(i, v);
      continue;
    }
    if (buckets_ == 0) continue;
    while (i >= BucketEnd(bucket_)) {
      FlushBucket();
      ++bucket_;
    }
    if (!have_) {
      lo_ = hi_ = i;
      lo_v_ = hi_v_ = v;
      have_ = true;
      continue;
    }
    // NaN compares false both ways: a NaN sample is never chosen over a number.
    if (v < lo_v_) {
      lo_ = i;
      lo_v_ = v;
    }
    if (v > hi_v_) {
      hi_ = i;
      hi_v_ = v;
    }
  }
}

void MinMaxDecimator::Finish() { FlushBucket(); }

}  // namespace db
