#pragma once
/// Side-by-side metrics of several runs on one scenario (`vesseltune compare`,
/// and the API's comparisons): each compared metric per axis with its ratio to
/// the best (smallest) value among the runs.
#include <string>
#include <vector>

#include "server/codec/json_io.h"
#include "server/study/study_runner.h"

namespace vt {

struct ComparedMetric {
  const char* key;    ///< JSON key, as in MetricsToJson
  const char* label;  ///< table heading
  Axis3 Metrics::*field;
};

/// ITAE, IAE, max |e| after settling, control energy, saturated fraction.
const std::vector<ComparedMetric>& ComparedMetrics();

/// Per axis: value / min over the list. 1 when the axis is all zeros, +inf for
/// a non-zero value when the best is zero, NaN when any value is not finite.
std::vector<Axis3> RatioToBest(const std::vector<Axis3>& values);
/// The same for one number per run (the ITAE sum).
std::vector<double> RatioToBest(const std::vector<double>& values);

double Sum(const Axis3& a);

/// Per run, each compared metric's ratio to the best run's, plus the ITAE
/// sum's: {key: [x, y, psi], ..., "itae_sum": r}; non-finite ratios are null.
std::vector<json> RatiosToBestJson(const std::vector<Metrics>& metrics);

/// What a stored comparison keeps as its spec: {"scenario": name,
/// "controllers": [name...], "params": {name: {...}}} (only the controllers
/// given parameters), the form POST /api/compare takes.
json ComparisonSpecJson(const std::vector<StudyRun>& runs);

/// {"scenario": name, "order": [controller...], "controllers": {name: {"params",
/// "metrics", "ratio_to_best": {key: [x, y, psi], "itae_sum": r}}}}. Non-finite
/// ratios are null.
json ComparisonToJson(const std::vector<StudyRun>& runs);

/// One table: a block per compared metric, rows per controller, "value (ratio)" per axis.
std::string ComparisonTable(const std::vector<StudyRun>& runs);

}  // namespace vt
