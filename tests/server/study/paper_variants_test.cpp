// reproduce --variant: the catalogue, how a variant changes a job, and the
// measured fit of the conventions to the paper's Tables 3 and 4.
#include "server/study/paper_variants.h"

#include <gtest/gtest.h>

#include <set>

#include "engine/config_error.h"
#include "server/study/paper_results.h"
#include "server/study/reproduction.h"

namespace vt {
namespace {

/// tlc's ITAE (under the variant's convention) on both cases, case-major.
std::vector<Axis3> TlcItae(const std::string &variant_name) {
  const PaperVariant &v = FindPaperVariant(variant_name);
  std::vector<StudyJob> jobs;
  for (StudyJob &job : ReproductionJobs()) {
    if (job.config.name != "tlc") continue;
    v.overrides.Apply(job);
    jobs.push_back(job);
  }
  SimOptions options;
  options.record = false;
  std::vector<Axis3> out;
  for (const StudyRun &r : RunStudy(jobs, options)) out.push_back(v.Itae(r.result.metrics));
  return out;
}

Axis3 Paper(size_t c) { return PaperCases()[c].Find("tlc")->itae; }

TEST(PaperVariants, NamesAreUniqueAndFaithfulIsFirstAndUnchanged) {
  std::set<std::string> names;
  for (const PaperVariant &v : PaperVariants()) EXPECT_TRUE(names.insert(v.name).second) << v.name;
  const PaperVariant &f = PaperVariants().front();
  EXPECT_EQ(f.name, "faithful");
  EXPECT_TRUE(f.overrides.Describe().empty());
  EXPECT_EQ(f.itae, ItaeConvention::kAgainstReference);
  EXPECT_NO_THROW(FindPaperVariant(BestFittingVariant()));
}

TEST(PaperVariants, UnknownNameIsAConfigErrorNamingTheFlagAndTheKnownOnes) {
  try {
    FindPaperVariant("nope");
    FAIL();
  } catch (const ConfigError &e) {
    EXPECT_EQ(e.field(), "--variant");
    EXPECT_NE(std::string(e.what()).find("loop-error"), std::string::npos) << e.what();
  }
}

TEST(PaperVariants, OverridesReachTheScenarioOfEveryControllerAndTheParametersOfTlcOnly) {
  const StudyOverrides o{.eta0 = Vec3(0.5, 0.5, 0.0),
                         .h = 1e-3,
                         .tau_limit = 20.0,
                         .theta = 2.0,
                         .disturbance_scale = 3.0,
                         .tlc = {{"beta1", 10.0}, {"h1", 1e-3}}};
  for (StudyJob job : ReproductionJobs()) {
    const Scenario before = job.scenario;
    job.config.params["h1"] = 0.002;  // a user's explicit value wins over the variant's
    o.Apply(job);
    EXPECT_EQ(job.scenario.eta0, Vec3(0.5, 0.5, 0.0));
    EXPECT_EQ(job.scenario.h, 1e-3);
    EXPECT_EQ(job.scenario.tau_max, Vec3::Constant(20.0));
    EXPECT_EQ(job.scenario.tau_min, Vec3::Constant(-20.0));
    EXPECT_EQ(job.scenario.theta, Vec3::Constant(2.0));
    EXPECT_DOUBLE_EQ(job.scenario.disturbance.axes[1].constant, 3.0 * before.disturbance.axes[1].constant);
    EXPECT_EQ(job.config.params.at("h1"), 0.002);
    EXPECT_EQ(job.config.params.count("beta1"), job.config.name == "tlc" ? 1u : 0u);
  }
}

// The paper's psi figures (0.102, 1.141) are out of reach of ITAE against
// eta_d: the NTD's two-sample lag alone costs 18.0 in psi. Against the loop's
// own error with the heading starting on the reference they are met.
TEST(PaperVariants, TheConventionDecidesPsi) {
  const std::vector<Axis3> faithful = TlcItae("faithful");
  const std::vector<Axis3> loop = TlcItae("loop-error-heading-on-reference");
  for (size_t c = 0; c < 2; ++c) {
    EXPECT_GT(faithful[c][2] / Paper(c)[2], 15.0) << c;  // measured 179, 16.2
    EXPECT_LT(loop[c][2] / Paper(c)[2], 2.0) << c;       // measured 1.92, 1.13
    EXPECT_GT(loop[c][2] / Paper(c)[2], 1.0) << c;
  }
}

// Measured: case 1 [2.424, 2.934, 0.0766], case 2 [7.111, 7.083, 0.5799],
// per-axis ratio to the paper 0.51-2.07. Deterministic: 0.5 % covers
// floating-point differences between compilers.
TEST(PaperVariants, TheBestFittingVariantMeetsThePaperWithinItsMeasuredRatios) {
  const std::vector<Axis3> ours = TlcItae(BestFittingVariant());
  const Axis3 measured[2] = {{2.424, 2.934, 0.0766}, {7.111, 7.083, 0.5799}};
  double worst = 1.0;
  for (size_t c = 0; c < 2; ++c) {
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(ours[c][a], measured[c][a], 0.005 * measured[c][a]) << c << " " << a;
      const double r = ours[c][a] / Paper(c)[a];
      worst = std::max(worst, std::max(r, 1.0 / r));
    }
  }
  EXPECT_LT(worst, 2.08);
}

}  // namespace
}  // namespace vt
