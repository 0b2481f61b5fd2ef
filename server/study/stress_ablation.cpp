#include "server/study/stress_ablation.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "engine/tlc/param_names.h"
#include "server/study/comparison.h"

namespace vt {
namespace {

// Section V.A's rule kept: omega_2 = 4 omega_1 on every axis.
std::map<std::string, double> Bandwidths(double omega1) {
  std::map<std::string, double> m;
  for (int j = 0; j < tlc::kAxes; ++j) {
    m[tlc::KinematicBandwidth(j)] = omega1;
    m[tlc::KineticBandwidth(j)] = 4.0 * omega1;
  }
  return m;
}

std::map<std::string, double> Merge(std::map<std::string, double> a, const std::map<std::string, double> &b) {
  a.insert(b.begin(), b.end());
  return a;
}

// The NN's and the robust term's laws scale with Psi^2 and Psi ~ P2 ~ q2: at
// q2 = 1 they stay near zero; q2 = 10-30 with little leakage lets them act.
const std::map<std::string, double> kStrongNn = {{"q2", 30.0}, {"kappa", 1e-4}, {"gamma1", 10.0}, {"robust", 0.0}};
const std::map<std::string, double> kStrongRobust = {{"q2", 10.0}, {"gamma", 1e-3}, {"nn", 0.0}};

StudyJob Job(const StressCase &c, const std::string &removed) {
  StudyJob job{FindScenario(c.scenario), ControllerConfig{"tlc", {}, {}}};
  if (!removed.empty()) job.config.params[removed] = 0.0;
  c.overrides.Apply(job);
  return job;
}

double ChangePercent(double value, double base) { return 100.0 * (value - base) / base; }

std::string Change(const json &percent) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.1f%%", percent.get<double>());
  return buf;
}

}  // namespace

const std::vector<StressCase> &StressCases() {
  static const std::vector<StressCase> cases = {
      {"defaults", "paper-case2", "the defaults", {}, {"eso", "nn", "robust", "aux"}},
      {"theta-20",
       "paper-case2",
       "unmodeled dynamics 3.3 x case 2's (theta = 20 I)",
       {.theta = 20.0},
       {"nn", "robust"}},
      {"no-eso-strong-nn",
       "paper-case1",
       "ESO off, NN strong (q2 = 30, kappa = 1e-4, gamma1 = 10), robust off",
       {.tlc = Merge({{"eso", 0.0}}, kStrongNn)},
       {"nn"}},
      {"no-eso-strong-nn-case2",
       "paper-case2",
       "no-eso-strong-nn in case 2",
       {.tlc = Merge({{"eso", 0.0}}, kStrongNn)},
       {"nn"}},
      {"slow-eso-strong-nn",
       "paper-case1",
       "ESO slow (beta1 = 0.1), NN strong, robust off",
       {.tlc = Merge({{"beta1", 0.1}}, kStrongNn)},
       {"nn"}},
      {"strong-robust",
       "paper-case2",
       "robust term strong (q2 = 10, gamma = 1e-3), NN off",
       {.tlc = kStrongRobust},
       {"robust"}},
      {"slow-eso-strong-robust",
       "paper-case2",
       "ESO slow (beta1 = 0.5), robust term strong, NN off",
       {.tlc = Merge({{"beta1", 0.5}}, kStrongRobust)},
       {"robust"}},
      {"limits-9",
       "paper-case2",
       "actuator limits 9 (the sway disturbance peaks near 8.1 N)",
       {.tau_limit = 9.0},
       {"aux"}},
      {"limits-8", "paper-case2", "actuator limits 8 (sway saturated for long stretches)", {.tau_limit = 8.0}, {"aux"}},
      {"paper-structure",
       "paper-case2",
       "no anti-windup (the paper's structure) at omega_1 = 0.2, omega_2 = 0.8",
       {.tlc = Merge({{"anti_windup", 0.0}}, Bandwidths(0.2))},
       {"aux"}},
      {"paper-structure-strong-aux",
       "paper-case2",
       "paper-structure with a strong auxiliary system (k_s = 10, "
       "sigma = 1)",
       {.tlc = Merge({{"anti_windup", 0.0}, {"k_s", 10.0}, {"sigma", 1.0}}, Bandwidths(0.2))},
       {"aux"}},
      {"paper-structure-default-gains",
       "paper-case2",
       "no anti-windup at the default gains (loses the circle)",
       {.tlc = {{"anti_windup", 0.0}}},
       {"aux"}},
  };
  return cases;
}

std::vector<StudyJob> StressAblationJobs() {
  std::vector<StudyJob> jobs;
  for (const StressCase &c : StressCases()) {
    jobs.push_back(Job(c, ""));
    for (const std::string &removed : c.removed) jobs.push_back(Job(c, removed));
  }
  return jobs;
}

json StressAblationToJson(const std::vector<StudyRun> &runs) {
  json cases = json::array();
  size_t next = 0;
  for (const StressCase &c : StressCases()) {
    if (next + 1 + c.removed.size() > runs.size()) throw std::logic_error("stress ablation lacks runs");
    const double base = Sum(runs[next].result.metrics.itae_vs_filtered);
    json rows = json::array();
    for (size_t i = 0; i <= c.removed.size(); ++i, ++next) {
      const Metrics &m = runs[next].result.metrics;
      rows.push_back({{"removed", i == 0 ? "" : c.removed[i - 1]},
                      {"itae", AxisToJson(m.itae_vs_filtered)},
                      {"itae_sum", Sum(m.itae_vs_filtered)},
                      {"change_percent", ChangePercent(Sum(m.itae_vs_filtered), base)},
                      {"saturated_fraction", AxisToJson(m.saturated_fraction)},
                      {"diverged", m.diverged}});
    }
    cases.push_back({{"name", c.name},
                     {"scenario", c.scenario},
                     {"summary", c.summary},
                     {"overrides", c.overrides.Describe()},
                     {"rows", rows}});
  }
  return {{"metric", "itae_vs_filtered"}, {"cases", cases}};
}

std::string StressAblationTable(const std::vector<StudyRun> &runs) {
  const json j = StressAblationToJson(runs);
  std::string out =
      "tlc under stress: ITAE against eta_d* (the loop's error), "
      "every block on, then "
      "each block removed\n";
  char line[320];
  std::snprintf(line, sizeof line, "  %-30s %-8s %10s %10s %10s %10s %9s  %s\n", "case", "removed", "x", "y", "psi",
                "sum", "change", "saturated [x, y, psi]");
  out += line;
  for (const json &c : j["cases"]) {
    for (const json &r : c["rows"]) {
      const std::string removed = r["removed"].get<std::string>();
      const json &s = r["saturated_fraction"];
      std::snprintf(line, sizeof line,
                    "  %-30s %-8s %10.4g %10.4g %10.4g %10.4g %9s  [%.3g, "
                    "%.3g, %.3g]%s\n",
                    removed.empty() ? c["name"].get<std::string>().c_str() : "",
                    removed.empty() ? "-" : removed.c_str(), r["itae"][0].get<double>(), r["itae"][1].get<double>(),
                    r["itae"][2].get<double>(), r["itae_sum"].get<double>(),
                    removed.empty() ? "" : Change(r["change_percent"]).c_str(), s[0].get<double>(), s[1].get<double>(),
                    s[2].get<double>(), r["diverged"].get<bool>() ? "  DIVERGED" : "");
      out += line;
    }
  }
  out += "\n";
  for (const StressCase &c : StressCases()) out += "  " + c.name + " (" + c.scenario + "): " + c.summary + "\n";
  return out;
}

}  // namespace vt
