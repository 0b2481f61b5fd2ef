#pragma once
/// Min/max decimation for plots: the samples are cut into max_points / 2
/// equal buckets and each bucket keeps its minimum and its maximum sample (in
/// time order; one point when they coincide). Every spike and every stretch of
/// saturation survives, unlike plain striding or averaging. The first and last
/// samples are always kept so the plotted time span is exact.
#include <cstddef>
#include <span>
#include <vector>

namespace db {

/// Indices of the samples to keep, ascending, at most max(max_points, 2)
/// (max_points >= n keeps all).
std::vector<size_t> MinMaxIndices(std::span<const double> values, size_t max_points);

}  // namespace db
