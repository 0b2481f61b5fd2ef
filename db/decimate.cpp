#include "decimate.h"

#include <algorithm>

namespace db {

std::vector<size_t> MinMaxIndices(std::span<const double> values, size_t max_points) {
  const size_t n = values.size();
  std::vector<size_t> keep;
  max_points = std::max<size_t>(max_points, 2);
  if (n <= max_points) {
    keep.resize(n);
    for (size_t i = 0; i < n; ++i) keep[i] = i;
    return keep;
  }
  // Interior samples [1, n-1) in equal buckets, two points each; the ends apart.
  const size_t interior = n - 2;
  const size_t buckets = (max_points - 2) / 2;
  keep.reserve(2 + 2 * buckets);
  keep.push_back(0);
  for (size_t b = 0; b < buckets; ++b) {
    const size_t begin = 1 + b * interior / buckets;
    const size_t end = 1 + (b + 1) * interior / buckets;
    if (begin == end) continue;
    size_t lo = begin, hi = begin;
    for (size_t i = begin + 1; i < end; ++i) {
      // NaN compares false both ways: a NaN sample is never chosen over a number.
      if (values[i] < values[lo]) lo = i;
      if (values[i] > values[hi]) hi = i;
    }
    keep.push_back(std::min(lo, hi));
    if (lo != hi) keep.push_back(std::max(lo, hi));
  }
  keep.push_back(n - 1);
  return keep;
}

}  // namespace db
