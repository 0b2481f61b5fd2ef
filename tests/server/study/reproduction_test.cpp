// vesseltune reproduce: the paper's data, the eight runs, the figures, and the
// paper's headline claim as we measure it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "server/study/comparison.h"
#include "server/study/paper_figures.h"
#include "server/study/paper_results.h"
#include "server/study/reproduction.h"

namespace vt {
namespace {

const std::vector<StudyRun>& FullRuns() {
  static const std::vector<StudyRun> runs = [] {
    SimOptions options;
    options.record = false;
    return RunStudy(ReproductionJobs(), options);
  }();
  return runs;
}

const Metrics& MetricsOf(const std::string& scenario, const std::string& controller) {
  for (const StudyRun& r : FullRuns()) {
    if (r.scenario.name == scenario && r.config.name == controller) return r.result.metrics;
  }
  throw std::logic_error("no run " + scenario + "/" + controller);
}

// The text prints two decimals, sometimes truncated (6.706 -> 6.7).
TEST(PaperResults, PrintedPercentagesAgreeWithTheirTables) {
  for (const PaperCase& c : PaperCases()) {
    const PaperEntry* proposed = c.Find("tlc");
    ASSERT_NE(proposed, nullptr);
    for (const PaperEntry& e : c.entries) {
      if (&e == proposed) continue;
      for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(100.0 * proposed->itae[a] / e.itae[a], e.percent[a], 0.01) << c.table << " " << e.controller;
      }
    }
  }
}

TEST(Reproduction, RunsBothCasesWithAllFourControllers) {
  ASSERT_EQ(FullRuns().size(), 8u);
  for (const char* scenario : {"paper-case1", "paper-case2"}) {
    for (const std::string& controller : StudyControllers()) {
      const Metrics& m = MetricsOf(scenario, controller);
      EXPECT_FALSE(m.diverged) << scenario << "/" << controller;
      EXPECT_EQ(m.steps, 30000);
      for (int a = 0; a < 3; ++a) EXPECT_TRUE(std::isfinite(m.itae[a]) && m.itae[a] > 0.0);
    }
  }
}

TEST(Reproduction, JsonHoldsOursBesideThePapersWithConsistentPercentages) {
  const json j = ReproductionToJson(FullRuns());
  for (const PaperCase& c : PaperCases()) {
    const json& jc = j["cases"][c.scenario];
    EXPECT_EQ(jc["table"], c.table);
    const Axis3 tlc = MetricsOf(c.scenario, "tlc").itae;
    for (const PaperEntry& e : c.entries) {
      EXPECT_EQ(jc["paper"]["itae"][e.controller][1].get<double>(), e.itae[1]);
      const Axis3 ours = MetricsOf(c.scenario, e.controller).itae;
      EXPECT_EQ(jc["controllers"][e.controller]["itae"][2].get<double>(), ours[2]);
      if (e.controller == "tlc") continue;
      EXPECT_DOUBLE_EQ(jc["controllers"][e.controller]["percent"][0].get<double>(), 100.0 * tlc[0] / ours[0]);
    }
  }
}

// Measured at the defaults (docs/controllers.md): ITAE sum of tlc / baseline
// on paper-case2 = 0.110 (backstepping), 0.099 (adsmc), 0.414 (pid).
// Asserted with a margin of ~1.45x on the closest one (pid).
TEST(Reproduction, TlcBeatsEveryBaselineOnItaeSumInPaperCase2) {
  const double tlc = Sum(MetricsOf("paper-case2", "tlc").itae);
  for (const char* baseline : {"backstepping", "adsmc", "pid"}) {
    const double ratio = tlc / Sum(MetricsOf("paper-case2", baseline).itae);
    EXPECT_LT(ratio, 0.6) << baseline;
  }
}

TEST(PaperFigures, WritesFigures4To13WithHeadersAndOneColumnGroupPerController) {
  std::vector<StudyJob> jobs = ReproductionJobs();
  for (StudyJob& j : jobs) j.scenario.T = 2.0;
  SimOptions options;
  options.record_every = 10;
  const std::vector<StudyRun> runs = RunStudy(jobs, options);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "vesseltune_study_figures_test";
  std::filesystem::remove_all(dir);
  const std::vector<std::string> files = WritePaperFigures(dir.string(), runs, "--out");
  ASSERT_EQ(files.size(), 10u);
  EXPECT_EQ(std::filesystem::path(files[0]).filename(), "fig04_trajectory.csv");
  EXPECT_EQ(std::filesystem::path(files[9]).filename(), "fig13_unmodeled_error.csv");
  auto header = [](const std::string& path, size_t* rows) {
    std::ifstream in(path);
    std::string line, first;
    std::getline(in, first);
    *rows = 0;
    while (std::getline(in, line)) ++*rows;
    return first;
  };
  size_t rows = 0;
  EXPECT_EQ(header(files[0], &rows),
            "t,x_d,y_d,x_tlc,y_tlc,x_backstepping,y_backstepping,x_adsmc,y_adsmc,x_pid,y_pid");
  EXPECT_EQ(rows, 21u);
  const std::string control = header(files[2], &rows);
  EXPECT_EQ(control.rfind("t,tau_max1,tau_max2,tau_max3,tau_min1,tau_min2,tau_min3,tau_o1_tlc", 0), 0u);
  // Only tlc estimates the disturbance; the baselines have no column.
  EXPECT_EQ(header(files[3], &rows), "t,d1,d2,d3,d_err1_tlc,d_err2_tlc,d_err3_tlc");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vt
