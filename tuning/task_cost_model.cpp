#include "task_cost_model.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace vt {
namespace {

std::vector<double> Features(const ParamMap& params) {
  std::vector<double> f;
  f.reserve(params.size());
  for (const auto& [name, value] : params) f.push_back(value > 0.0 ? std::log(value) : value);
  return f;
}

}  // namespace

double TaskCostModel::Predict(const ParamMap& params, size_t scenario) const {
  const auto it = by_scenario_.find(scenario);
  if (it == by_scenario_.end()) return 0.0;
  const Samples& s = it->second;
  const std::vector<double> f = Features(params);
  if (f.size() != s.low.size()) return 0.0;
  const std::vector<double> w = s.Weights();
  std::vector<std::pair<double, double>> by_distance;  // (squared distance, log seconds)
  by_distance.reserve(s.points.size());
  for (size_t i = 0; i < s.points.size(); ++i) {
    double d = 0.0;
    for (size_t a = 0; a < f.size(); ++a) d += w[a] * (f[a] - s.points[i][a]) * (f[a] - s.points[i][a]);
    by_distance.emplace_back(d, s.log_seconds[i]);
  }
  const size_t k = std::min(kNeighbours, by_distance.size());
  std::partial_sort(by_distance.begin(), by_distance.begin() + static_cast<std::ptrdiff_t>(k), by_distance.end());
  double sum = 0.0;
  for (size_t i = 0; i < k; ++i) sum += by_distance[i].second;
  return std::exp(sum / static_cast<double>(k));
}

void TaskCostModel::Add(const ParamMap& params, size_t scenario, double cpu_seconds) {
  if (!(cpu_seconds > 0.0)) return;
  Samples& s = by_scenario_[scenario];
  std::vector<double> f = Features(params);
  if (s.points.empty()) {
    s.low = s.high = f;
    s.sum_f.assign(f.size(), 0.0);
    s.sum_ff.assign(f.size(), 0.0);
    s.sum_fy.assign(f.size(), 0.0);
  } else if (f.size() != s.low.size()) {
    return;  // another parameter set than the scenario's so far: not comparable
  }
  const double y = std::log(cpu_seconds);
  for (size_t a = 0; a < f.size(); ++a) {
    s.low[a] = std::min(s.low[a], f[a]);
    s.high[a] = std::max(s.high[a], f[a]);
    s.sum_f[a] += f[a];
    s.sum_ff[a] += f[a] * f[a];
    s.sum_fy[a] += f[a] * y;
  }
  s.sum_y += y;
  s.sum_yy += y * y;
  s.count += 1.0;
  if (s.points.size() < kMaxPoints) {
    s.points.push_back(std::move(f));
    s.log_seconds.push_back(y);
  } else {
    s.points[s.next] = std::move(f);
    s.log_seconds[s.next] = y;
    s.next = (s.next + 1) % kMaxPoints;
  }
}

std::vector<double> TaskCostModel::Samples::Weights() const {
  const double n = count;
  const double var_y = sum_yy / n - (sum_y / n) * (sum_y / n);
  std::vector<double> w(low.size(), 0.0);
  for (size_t a = 0; a < w.size(); ++a) {
    const double range = high[a] - low[a];
    const double var_f = sum_ff[a] / n - (sum_f[a] / n) * (sum_f[a] / n);
    if (!(range > 0.0 && var_f > 0.0 && var_y > 0.0)) continue;
    const double cov = sum_fy[a] / n - (sum_f[a] / n) * (sum_y / n);
    w[a] = cov * cov / (var_f * var_y) / (range * range);
  }
  return w;
}

std::vector<size_t> LongestFirst(const std::vector<double>& predicted) {
  std::vector<size_t> order(predicted.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return predicted[a] > predicted[b]; });
  return order;
}

}  // namespace vt
