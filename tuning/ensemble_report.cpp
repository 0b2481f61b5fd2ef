#include "ensemble_report.h"

#include <algorithm>

namespace vt {

Spread SpreadOf(const std::vector<double>& values) {
  Spread s;
  if (values.empty()) return s;
  s.min = *std::min_element(values.begin(), values.end());
  s.max = *std::max_element(values.begin(), values.end());
  s.median = Quantile(values, 0.5);
  s.p90 = Quantile(values, 0.9);
  return s;
}

EnsembleDistribution Distribute(const ScenarioEnsemble& e, const std::string& metric,
                                const std::vector<ScenarioOutcome>& samples) {
  EnsembleDistribution d;
  if (samples.empty()) return d;
  std::vector<double> costs;
  std::array<std::vector<double>, 3> axes;
  for (const ScenarioOutcome& s : samples) {
    costs.push_back(s.cost);
    const Axis3& m = MetricAxes(metric, s.metrics);
    for (int i = 0; i < 3; ++i) axes[i].push_back(m[i]);
    d.diverged = d.diverged || s.metrics.diverged;
  }
  for (int i = 0; i < 3; ++i) d.axes[i] = SpreadOf(axes[i]);
  d.cost = SpreadOf(costs);
  d.worst_index = static_cast<int>(std::max_element(costs.begin(), costs.end()) - costs.begin());
  d.aggregate = AggregateCosts(e, costs);
  return d;
}

}  // namespace vt
