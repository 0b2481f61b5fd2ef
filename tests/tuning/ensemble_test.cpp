// Scenario ensembles: portable, reproducible draws; the stated distributions;
// the aggregates' formulas; and a tuning job's ensemble report.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/config_error.h"
#include "engine/controller_registry.h"
#include "test_objectives.h"
#include "tuning/ensemble.h"
#include "tuning/portable_random.h"

namespace vt {
namespace {

ScenarioEnsemble PaperEnsemble(int samples, std::uint64_t seed) {
  ScenarioEnsemble e;
  e.base = FindScenario("paper-case2");
  e.samples = samples;
  e.seed = seed;
  e.vary = {{"vessel.m11", {DistributionKind::kRelUniform, 0.2}},
            {"theta", {DistributionKind::kRelUniform, 0.3}},
            {"eta0", {DistributionKind::kNormal, 0.5}},
            {"disturbance.phase", {DistributionKind::kUniform, 0.0, 2.0 * M_PI}},
            {"tau_limits", {DistributionKind::kRelUniform, 0.1}}};
  return e;
}

TEST(PortableRandom, FollowsTheStandardsMersenneTwister) {
  // The C++ standard fixes mt19937_64's 10000th output for the default seed.
  PortableRandom r(5489u);
  for (int i = 0; i < 9999; ++i) r.Uniform();
  EXPECT_EQ(r.Uniform(), static_cast<double>(9981545732273789042ULL >> 11) * 0x1.0p-53);
}

TEST(Ensemble, SameSeedSameSamplesAndEachSampleAlone) {
  const ScenarioEnsemble e = PaperEnsemble(16, 7);
  const std::vector<Scenario> a = DrawEnsemble(e), b = DrawEnsemble(e);
  ASSERT_EQ(a.size(), 16u);
  for (int i = 0; i < 16; ++i) {
    const Scenario alone = DrawSample(e, i);
    EXPECT_EQ(a[i].vessel.m11, b[i].vessel.m11);
    EXPECT_EQ(a[i].vessel.m11, alone.vessel.m11);
    EXPECT_EQ(a[i].eta0, alone.eta0);
    EXPECT_EQ(a[i].theta, alone.theta);
    EXPECT_EQ(alone.name, "paper-case2#" + std::to_string(i));
  }
  EXPECT_NE(a[0].vessel.m11, a[1].vessel.m11);
  EXPECT_NE(DrawSample(PaperEnsemble(16, 8), 0).vessel.m11, a[0].vessel.m11);
  EXPECT_EQ(HeldOut(e).seed, 8u);
}

TEST(Ensemble, DrawsFollowTheirDistributions) {
  const ScenarioEnsemble e = PaperEnsemble(2000, 3);
  const Scenario base = e.base;
  double sum = 0.0, sq = 0.0, lo = 1e9, hi = -1e9;
  for (const Scenario& s : DrawEnsemble(e)) {
    EXPECT_GE(s.vessel.m11, base.vessel.m11 * 0.8);
    EXPECT_LT(s.vessel.m11, base.vessel.m11 * 1.2);
    EXPECT_EQ(s.vessel.m22, base.vessel.m22);  // not varied
    lo = std::min(lo, s.vessel.m11);
    hi = std::max(hi, s.vessel.m11);
    const double d = s.eta0[0] - base.eta0[0];
    sum += d;
    sq += d * d;
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(s.tau_max[i] / base.tau_max[i], s.tau_min[i] / base.tau_min[i], 1e-12);  // one draw for both
      for (size_t h = 0; h < s.disturbance.axes[i].harmonics.size(); ++h) {
        const Harmonic &got = s.disturbance.axes[i].harmonics[h], &was = base.disturbance.axes[i].harmonics[h];
        EXPECT_NEAR(std::hypot(got.sin_amp, got.cos_amp), std::hypot(was.sin_amp, was.cos_amp), 1e-9);
      }
    }
  }
  EXPECT_LT(lo, base.vessel.m11 * 0.81);  // the whole range is used
  EXPECT_GT(hi, base.vessel.m11 * 1.19);
  const double mean = sum / 2000.0, sd = std::sqrt(sq / 2000.0 - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4.0 * 0.5 / std::sqrt(2000.0));
  EXPECT_NEAR(sd, 0.5, 0.05);
}

TEST(Ensemble, AggregatesFollowTheirFormulas) {
  ScenarioEnsemble e;
  const std::vector<double> costs = {3.0, 1.0, 10.0, 2.0, 4.0};
  e.aggregate = EnsembleAggregate::kMean;
  EXPECT_DOUBLE_EQ(AggregateCosts(e, costs), 4.0);
  e.aggregate = EnsembleAggregate::kMax;
  EXPECT_EQ(AggregateCosts(e, costs), 10.0);
  e.aggregate = EnsembleAggregate::kCvar;
  e.alpha = 0.4;  // the worst ceil(0.4 x 5) = 2
  EXPECT_DOUBLE_EQ(AggregateCosts(e, costs), 7.0);
  e.alpha = 0.3;  // ceil(1.5) = 2 as well
  EXPECT_DOUBLE_EQ(AggregateCosts(e, costs), 7.0);
  e.aggregate = EnsembleAggregate::kQuantile;
  e.q = 0.5;
  EXPECT_DOUBLE_EQ(AggregateCosts(e, costs), 3.0);
  e.q = 0.9;  // h = 3.6: 4 + 0.6 (10 - 4)
  EXPECT_DOUBLE_EQ(AggregateCosts(e, costs), 7.6);
}

TEST(Ensemble, BadInputNamesTheField) {
  ScenarioEnsemble e = PaperEnsemble(4, 1);
  e.vary["vessel.m99"] = {DistributionKind::kRelUniform, 0.1};
  try {
    ValidateEnsemble(e);
    FAIL();
  } catch (const ConfigError& err) {
    EXPECT_EQ(err.field(), "vary.vessel.m99");
  }
  e = PaperEnsemble(0, 1);
  EXPECT_THROW(ValidateEnsemble(e), ConfigError);
  e = PaperEnsemble(4, 1);
  e.vary["vessel.m11"] = {DistributionKind::kRelUniform, 1.5};  // a mass could reach zero or below
  EXPECT_THROW(ValidateEnsemble(e), ConfigError);
}

TEST(Ensemble, CountsAsOneEntryAndBatchesMatchSingleEvaluations) {
  Scenario plain = FindScenario("paper-case1");
  plain.T = 5.0;
  ScenarioEnsemble e = PaperEnsemble(3, 5);
  e.base.T = 5.0;
  e.aggregate = EnsembleAggregate::kMax;
  SimulationObjective objective("pid", {plain}, ObjectiveSpec{}, 2, {{"itae"}, {"effort"}}, {e});
  const ParamMap defaults = ParamValues::Resolve(FindController("pid").schema, {}).values();
  ParamMap other = defaults;
  other["kp_1"] *= 2.0;
  const std::atomic<bool> no{false};
  const auto one = objective.Evaluate(defaults, false, no);
  ASSERT_TRUE(one);
  ASSERT_EQ(one->scenarios.size(), 4u);
  EXPECT_EQ(one->scenarios[2].scenario, "paper-case2#1");
  const double worst = std::max({one->scenarios[1].cost, one->scenarios[2].cost, one->scenarios[3].cost});
  EXPECT_EQ(one->objective, one->scenarios[0].cost + worst);
  ASSERT_EQ(one->objectives.size(), 2u);
  EXPECT_EQ(one->objectives[0], one->objective);  // itae with weights 1 is the cost
  const auto batch = objective.EvaluateBatch({other, defaults}, false, no);
  ASSERT_TRUE(batch[0] && batch[1]);
  EXPECT_EQ(batch[1]->objective, one->objective);
  EXPECT_EQ(batch[1]->objectives, one->objectives);
  EXPECT_NE(batch[0]->objective, one->objective);
}

TEST(Ensemble, TuningReportsTheBestAndBaselineAndAHeldOutEnsemble) {
  TuningSpec spec;
  spec.controller = "pid";
  ScenarioEnsemble e = PaperEnsemble(6, 11);
  e.base.T = 10.0;
  e.base.settle_time = 0.0;
  e.aggregate = EnsembleAggregate::kCvar;
  e.alpha = 0.5;
  spec.ensembles = {e};
  spec.parameters = {{"kp_1", 1.0, 200.0, ParamScale::kLog}, {"kd_1", 1.0, 200.0, ParamScale::kLog}};
  spec.algorithm = Algorithm::kPagmoCmaes;
  spec.max_evals = 16;
  spec.threads = 2;
  spec.keep_runs = KeepRuns::kNone;
  const TuningResult r = RunTuning(spec);
  ASSERT_TRUE(r.best);
  ASSERT_EQ(r.ensembles.size(), 1u);
  const EnsembleReport& rep = r.ensembles[0];
  EXPECT_EQ(rep.samples, 6);
  EXPECT_EQ(rep.held_out_seed, 12u);
  ASSERT_EQ(r.best->scenarios.size(), 6u);
  EXPECT_EQ(rep.best.aggregate, r.best->objective);  // the ensemble is the job's one group
  EXPECT_EQ(rep.baseline.aggregate, r.baseline.objective);
  double worst = -1.0;
  for (const ScenarioOutcome& s : r.best->scenarios) worst = std::max(worst, s.cost);
  EXPECT_EQ(r.best->scenarios[rep.best.worst_index].cost, worst);
  EXPECT_EQ(rep.best.cost.max, worst);
  EXPECT_LE(rep.best.cost.min, rep.best.cost.median);
  EXPECT_LE(rep.best.cost.median, rep.best.cost.p90);
  EXPECT_LE(rep.best.axes[0].p90, rep.best.axes[0].max);
  ASSERT_TRUE(rep.has_held_out);
  EXPECT_NE(rep.held_out_best.aggregate, rep.best.aggregate);  // other samples
  EXPECT_GT(rep.held_out_best.aggregate, 0.0);
}

}  // namespace
}  // namespace vt
