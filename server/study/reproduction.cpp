#include "server/study/reproduction.h"

#include <algorithm>
#include <cmath>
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

const char* const kAxis[3] = {"x", "y", "psi"};

const std::string& Proposed() { return StudyControllers().front(); }

Axis3 Ratio(const Axis3& ours, const Axis3& paper) {
  return {ours[0] / paper[0], ours[1] / paper[1], ours[2] / paper[2]};
}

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

std::string ConventionNote(const std::vector<StudyRun>& runs, const PaperVariant& variant) {
  double lo = INFINITY, hi = 0.0, furthest = 0.0, lag = 0.0, total = 0.0;
  std::string where;
  for (const PaperCase& c : PaperCases()) {
    const Metrics& m = RequireRun(runs, c.scenario, Proposed()).result.metrics;
    const Axis3 r = Ratio(variant.Itae(m), c.Find(Proposed())->itae);
    for (int a = 0; a < 3; ++a) {
      lo = std::min(lo, r[a]);
      hi = std::max(hi, r[a]);
      const double off = std::max(r[a], 1.0 / r[a]);
      if (off > furthest) {
        furthest = off;
        where = c.scenario + " " + kAxis[a];
      }
    }
    total += Sum(m.itae);
    lag += Sum(m.itae) - Sum(m.itae_vs_filtered);
  }
  char line[256];
  std::snprintf(line, sizeof line,
                "tlc / paper per axis %.3g-%.3g (furthest: %s); the reference filter's lag is %.0f %% of tlc's "
                "ITAE against eta_d",
                lo, hi, where.c_str(), 100.0 * lag / total);
  return line;
}

json ReproductionToJson(const std::vector<StudyRun>& runs, const PaperVariant& variant) {
  json cases = json::object();
  for (const PaperCase& c : PaperCases()) {
    const Axis3& proposed = variant.Itae(RequireRun(runs, c.scenario, Proposed()).result.metrics);
    json controllers = json::object(), ratio = json::object();
    for (const std::string& name : StudyControllers()) {
      const StudyRun& run = RequireRun(runs, c.scenario, name);
      const Metrics& m = run.result.metrics;
      const json summary = SimulationSummaryToJson(run.scenario, run.config, run.result);
      json entry = {{"itae", AxisToJson(m.itae)},
                    {"itae_sum", Sum(m.itae)},
                    {"itae_vs_filtered", AxisToJson(m.itae_vs_filtered)},
                    {"itae_compared", AxisToJson(variant.Itae(m))},
                    {"params", summary["params"]},
                    {"metrics", summary["metrics"]}};
      if (name != Proposed()) entry["percent"] = AxisToJson(Percent(proposed, variant.Itae(m)));
      if (const PaperEntry* paper = c.Find(name)) ratio[name] = AxisToJson(Ratio(variant.Itae(m), paper->itae));
      controllers[name] = entry;
    }
    json paper_itae = json::object(), paper_percent = json::object();
    for (const PaperEntry& e : c.entries) {
      paper_itae[e.controller] = AxisToJson(e.itae);
      if (e.controller != Proposed()) paper_percent[e.controller] = AxisToJson(e.percent);
    }
    cases[c.scenario] = {{"table", c.table},
                         {"controllers", controllers},
                         {"ratio_to_paper", ratio},
                         {"paper", {{"itae", paper_itae}, {"percent", paper_percent}}}};
  }
  return {{"variant", variant.name},
          {"variant_summary", variant.summary},
          {"convention", variant.Convention()},
          {"convention_note", ConventionNote(runs, variant)},
          {"cases", cases},
          {"controllers", StudyControllers()}};
}

std::string ReproductionTable(const std::vector<StudyRun>& runs, const PaperVariant& variant) {
  std::string out = "variant " + variant.name + ": " + variant.Convention() + "\n  " + ConventionNote(runs, variant) +
                    "\n\n";
  char line[256];
  const char* kItae = "%11.4g %11.4g %11.4g";
  const char* kPercent = "%10.3g%% %10.3g%% %10.3g%%";
  for (const PaperCase& c : PaperCases()) {
    const Scenario s = FindScenario(c.scenario);
    std::snprintf(line, sizeof line, "%s (paper's %s), T = %g s, h = %g s: ITAE = int t |%s - eta| dt\n",
                  c.scenario.c_str(), c.table.c_str(), s.T, RequireRun(runs, c.scenario, Proposed()).scenario.h,
                  variant.itae == ItaeConvention::kAgainstFiltered ? "eta_d*" : "eta_d");
    out += line;
    std::snprintf(line, sizeof line, "  %-14s %11s %11s %11s | %11s %11s %11s\n", "ITAE", "ours x", "ours y",
                  "ours psi", "paper x", "paper y", "paper psi");
    out += line;
    const Axis3& proposed = variant.Itae(RequireRun(runs, c.scenario, Proposed()).result.metrics);
    for (const std::string& name : StudyControllers()) {
      const Metrics& m = RequireRun(runs, c.scenario, name).result.metrics;
      const PaperEntry* paper = c.Find(name);
      std::snprintf(line, sizeof line, "  %-14s %s | %s%s%s\n", name.c_str(), Triple(variant.Itae(m), kItae).c_str(),
                    paper ? Triple(paper->itae, kItae).c_str() : "",
                    paper ? ("  ratio " + Triple(Ratio(variant.Itae(m), paper->itae), "%.3g %.3g %.3g")).c_str() : "",
                    m.diverged ? "  DIVERGED" : "");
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
                    Triple(Percent(proposed, variant.Itae(m)), kPercent).c_str(),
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
