#include "server/study/comparison.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace vt {
namespace {

double Ratio(double value, double best) {
  if (!std::isfinite(value) || !std::isfinite(best)) return std::numeric_limits<double>::quiet_NaN();
  if (best == 0.0) return value == 0.0 ? 1.0 : std::numeric_limits<double>::infinity();
  return value / best;
}

json RatioJson(double r) { return std::isfinite(r) ? json(r) : json(nullptr); }

std::string Cell(double value, double ratio) {
  char buf[64];
  if (std::isfinite(ratio)) {
    std::snprintf(buf, sizeof buf, "%10.4g (%6.3g)", value, ratio);
  } else {
    std::snprintf(buf, sizeof buf, "%10.4g (%6s)", value, "-");
  }
  return buf;
}

std::vector<Metrics> MetricsOf(const std::vector<StudyRun>& runs) {
  std::vector<Metrics> out;
  for (const StudyRun& r : runs) out.push_back(r.result.metrics);
  return out;
}

std::vector<Axis3> Column(const std::vector<Metrics>& metrics, Axis3 Metrics::*field) {
  std::vector<Axis3> out;
  for (const Metrics& m : metrics) out.push_back(m.*field);
  return out;
}

std::vector<double> ItaeSums(const std::vector<Metrics>& metrics) {
  std::vector<double> out;
  for (const Metrics& m : metrics) out.push_back(Sum(m.itae));
  return out;
}

}  // namespace

double Sum(const Axis3& a) { return a[0] + a[1] + a[2]; }

const std::vector<ComparedMetric>& ComparedMetrics() {
  static const std::vector<ComparedMetric> table = {
      {"itae", "ITAE = int t |e| dt", &Metrics::itae},
      {"iae", "IAE = int |e| dt", &Metrics::iae},
      {"max_error_after_settle", "max |e| after settling", &Metrics::max_error_after_settle},
      {"control_energy", "control energy int |tau| dt", &Metrics::control_energy},
      {"saturated_fraction", "saturated fraction", &Metrics::saturated_fraction},
  };
  return table;
}

std::vector<double> RatioToBest(const std::vector<double>& values) {
  double best = std::numeric_limits<double>::infinity();
  for (double v : values) best = std::min(best, v);
  std::vector<double> out;
  for (double v : values) out.push_back(Ratio(v, best));
  return out;
}

std::vector<Axis3> RatioToBest(const std::vector<Axis3>& values) {
  std::vector<Axis3> out(values.size());
  for (int a = 0; a < 3; ++a) {
    std::vector<double> axis;
    for (const Axis3& v : values) axis.push_back(v[a]);
    const std::vector<double> r = RatioToBest(axis);
    for (size_t i = 0; i < values.size(); ++i) out[i][a] = r[i];
  }
  return out;
}

std::vector<json> RatiosToBestJson(const std::vector<Metrics>& metrics) {
  std::vector<json> ratios(metrics.size(), json::object());
  for (const ComparedMetric& m : ComparedMetrics()) {
    const std::vector<Axis3> r = RatioToBest(Column(metrics, m.field));
    for (size_t i = 0; i < metrics.size(); ++i) {
      ratios[i][m.key] = {RatioJson(r[i][0]), RatioJson(r[i][1]), RatioJson(r[i][2])};
    }
  }
  const std::vector<double> sum_ratio = RatioToBest(ItaeSums(metrics));
  for (size_t i = 0; i < metrics.size(); ++i) ratios[i]["itae_sum"] = RatioJson(sum_ratio[i]);
  return ratios;
}

json ComparisonToJson(const std::vector<StudyRun>& runs) {
  json order = json::array(), controllers = json::object();
  const std::vector<json> ratios = RatiosToBestJson(MetricsOf(runs));
  for (size_t i = 0; i < runs.size(); ++i) {
    const StudyRun& run = runs[i];
    json entry = SimulationSummaryToJson(run.scenario, run.config, run.result);
    entry["ratio_to_best"] = ratios[i];
    order.push_back(run.config.name);
    controllers[run.config.name] = entry;
  }
  return {{"scenario", runs.empty() ? std::string() : runs.front().scenario.name},
          {"order", order},
          {"controllers", controllers}};
}

json ComparisonSpecJson(const std::vector<StudyRun>& runs) {
  json names = json::array(), params = json::object();
  for (const StudyRun& run : runs) {
    names.push_back(run.config.name);
    if (!run.config.params.empty()) params[run.config.name] = run.config.params;
  }
  return {{"scenario", runs.empty() ? std::string() : runs.front().scenario.name},
          {"controllers", names},
          {"params", params}};
}

std::string ComparisonTable(const std::vector<StudyRun>& runs) {
  std::string out;
  char line[256];
  auto header = [&](const char* label, bool with_sum) {
    std::snprintf(line, sizeof line, "\n%-28s %19s %19s %19s%s\n", label, "x / surge", "y / sway", "psi / yaw",
                  with_sum ? "                 sum" : "");
    out += line;
  };
  const std::vector<Metrics> metrics = MetricsOf(runs);
  const std::vector<double> sums = ItaeSums(metrics);
  const std::vector<double> sum_ratio = RatioToBest(sums);
  for (const ComparedMetric& m : ComparedMetrics()) {
    const bool with_sum = m.field == &Metrics::itae;
    header(m.label, with_sum);
    const std::vector<Axis3> values = Column(metrics, m.field);
    const std::vector<Axis3> ratio = RatioToBest(values);
    for (size_t i = 0; i < runs.size(); ++i) {
      std::snprintf(line, sizeof line, "  %-26s %s %s %s", runs[i].config.name.c_str(),
                    Cell(values[i][0], ratio[i][0]).c_str(), Cell(values[i][1], ratio[i][1]).c_str(),
                    Cell(values[i][2], ratio[i][2]).c_str());
      out += line;
      if (with_sum) {
        out += ' ';  // two appends: `" " + Cell(...)` trips GCC 12's -Wrestrict false positive
        out += Cell(sums[i], sum_ratio[i]);
      }
      out += runs[i].result.metrics.diverged ? "  DIVERGED\n" : "\n";
    }
  }
  return out;
}

}  // namespace vt
