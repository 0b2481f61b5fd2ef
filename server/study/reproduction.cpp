#include "server/study/reproduction.h"

#include <cstdio>
#include <stdexcept>

#include "server/study/comparison.h"
#include "engine/config_error.h"
#include "server/study/paper_results.h"

namespace vt {
namespace {

const StudyRun* FindRun(const std::vector<StudyRun>& runs, const std::string& scenario,
                        const std::string& controller) {
  for (const StudyRun& r : runs) {
    if (r.scenario.name == scenario && r.config.name == controller) return &r;
  }
  return nullptr;
}

const StudyRun& RequireRun(const std::vector<StudyRun>& runs, const std::string& scenario,
                           const std::string& controller) {
  const StudyRun* r = FindRun(runs, scenario, controller);
  if (r == nullptr) throw std::logic_error("reproduction lacks the run " + scenario + " / " + controller);
  return *r;
}

/// 100 ITAE_proposed / ITAE_baseline per axis.
Axis3 Percent(const Axis3& proposed, const Axis3& baseline) {
  return {100.0 * proposed[0] / baseline[0], 100.0 * proposed[1] / baseline[1], 100.0 * proposed[2] / baseline[2]};
}

const std::string& Proposed() { return StudyControllers().front(); }

std::string Triple(const Axis3& a, const char* format) {
  char buf[128];
  std::snprintf(buf, sizeof buf, format, a[0], a[1], a[2]);
  return buf;
}

}  // namespace

std::vector<StudyJob> ReproductionJobs() {
  std::vector<StudyJob> jobs;
  for (const PaperCase& c : PaperCases()) {
    const Scenario s = FindScenario(c.scenario);
    for (const std::string& name : StudyControllers()) jobs.push_back({s, ControllerConfig{name, {}, {}}});
  }
  return jobs;
}

json ReproductionToJson(const std::vector<StudyRun>& runs) {
  json cases = json::object();
  for (const PaperCase& c : PaperCases()) {
    const StudyRun& proposed = RequireRun(runs, c.scenario, Proposed());
    json controllers = json::object();
    for (const std::string& name : StudyControllers()) {
      const StudyRun& run = RequireRun(runs, c.scenario, name);
      const Metrics& m = run.result.metrics;
      const json summary = SimulationSummaryToJson(run.scenario, run.config, run.result);
      json entry = {{"itae", AxisToJson(m.itae)},
                    {"itae_sum", Sum(m.itae)},
                    {"itae_vs_filtered", AxisToJson(m.itae_vs_filtered)},
                    {"params", summary["params"]},
                    {"metrics", summary["metrics"]}};
      if (name != Proposed()) entry["percent"] = AxisToJson(Percent(proposed.result.metrics.itae, m.itae));
      controllers[name] = entry;
    }
    json paper_itae = json::object(), paper_percent = json::object();
    for (const PaperEntry& e : c.entries) {
      paper_itae[e.controller] = AxisToJson(e.itae);
      if (e.controller != Proposed()) paper_percent[e.controller] = AxisToJson(e.percent);
    }
    cases[c.scenario] = {{"table", c.table},
                         {"controllers", controllers},
                         {"paper", {{"itae", paper_itae}, {"percent", paper_percent}}}};
  }
  return {{"cases", cases}, {"controllers", StudyControllers()}};
}

std::string ReproductionTable(const std::vector<StudyRun>& runs) {
  std::string out;
  char line[256];
  const char* kItae = "%11.4g %11.4g %11.4g";
  const char* kPercent = "%10.3g%% %10.3g%% %10.3g%%";
  for (const PaperCase& c : PaperCases()) {
    const Scenario s = FindScenario(c.scenario);
    std::snprintf(line, sizeof line, "%s (paper's %s), T = %g s, h = %g s: ITAE = int t |eta_d - eta| dt\n",
                  c.scenario.c_str(), c.table.c_str(), s.T, s.h);
    out += line;
    std::snprintf(line, sizeof line, "  %-14s %11s %11s %11s | %11s %11s %11s\n", "ITAE", "ours x", "ours y",
                  "ours psi", "paper x", "paper y", "paper psi");
    out += line;
    const StudyRun& proposed = RequireRun(runs, c.scenario, Proposed());
    for (const std::string& name : StudyControllers()) {
      const Metrics& m = RequireRun(runs, c.scenario, name).result.metrics;
      const PaperEntry* paper = c.Find(name);
      std::snprintf(line, sizeof line, "  %-14s %s | %s%s\n", name.c_str(), Triple(m.itae, kItae).c_str(),
                    paper ? Triple(paper->itae, kItae).c_str() : "", m.diverged ? "  DIVERGED" : "");
      out += line;
    }
    std::snprintf(line, sizeof line, "  %-14s %11s %11s %11s | %11s %11s %11s\n",
                  (Proposed() + " / this").c_str(), "ours x", "ours y", "ours psi", "paper x", "paper y",
                  "paper psi");
    out += line;
    for (const std::string& name : StudyControllers()) {
      if (name == Proposed()) continue;
      const Metrics& m = RequireRun(runs, c.scenario, name).result.metrics;
      const PaperEntry* paper = c.Find(name);
      std::snprintf(line, sizeof line, "  %-14s %s | %s\n", name.c_str(),
                    Triple(Percent(proposed.result.metrics.itae, m.itae), kPercent).c_str(),
                    paper ? Triple(paper->percent, kPercent).c_str() : "");
      out += line;
    }
    std::snprintf(line, sizeof line, "  %-14s %11s %11s %11s\n", "ITAE vs eta_d*", "ours x", "ours y", "ours psi");
    out += line;
    for (const std::string& name : StudyControllers()) {
      const Metrics& m = RequireRun(runs, c.scenario, name).result.metrics;
      std::snprintf(line, sizeof line, "  %-14s %s\n", name.c_str(), Triple(m.itae_vs_filtered, kItae).c_str());
      out += line;
    }
    out += "\n";
  }
  return out;
}

}  // namespace vt
