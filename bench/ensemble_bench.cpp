// A robust tlc job over a paper-case2 ensemble: wall time, and the best's
// worst-case ITAE sum (x + y + psi, max over the samples) against the
// defaults' on the same samples and on a held-out ensemble. Run:
//   ./build/bench/ensemble_bench [samples=64] [evals=500] [threads=2] [algorithm=pagmo:cmaes]
// The ensemble: vessel masses and dampings +-20 %, theta +-30 %, disturbance
// amplitudes +-50 % and phases anywhere, eta0 offsets N(0, 0.5 m / rad);
// aggregate cvar 0.1 (the mean of the worst 10 %).
#include <chrono>
#include <cstdio>
#include <string>

#include "engine/controller_registry.h"
#include "tuning/tuner.h"

namespace {

double WorstItaeSum(const std::vector<vt::ScenarioOutcome>& samples) {
  double worst = 0.0;
  for (const vt::ScenarioOutcome& s : samples) {
    worst = std::max(worst, s.metrics.itae[0] + s.metrics.itae[1] + s.metrics.itae[2]);
  }
  return worst;
}

}  // namespace

int main(int argc, char** argv) {
  const int samples = argc > 1 ? std::stoi(argv[1]) : 64;
  const long evals = argc > 2 ? std::stol(argv[2]) : 500;
  const int threads = argc > 3 ? std::stoi(argv[3]) : 2;
  const std::string algorithm = argc > 4 ? argv[4] : "pagmo:cmaes";

  vt::TuningSpec spec;
  spec.controller = "tlc";
  vt::ScenarioEnsemble e;
  e.base = vt::FindScenario("paper-case2");
  e.samples = samples;
  e.seed = 7;
  const vt::Distribution mass{vt::DistributionKind::kRelUniform, 0.2};
  for (const char* k : {"vessel.m11", "vessel.m22", "vessel.m33", "vessel.d11", "vessel.d22", "vessel.d33"}) {
    e.vary[k] = mass;
  }
  e.vary["theta"] = {vt::DistributionKind::kRelUniform, 0.3};
  e.vary["disturbance.amplitude"] = {vt::DistributionKind::kRelUniform, 0.5};
  e.vary["disturbance.phase"] = {vt::DistributionKind::kUniform, 0.0, 6.283185307179586};
  e.vary["eta0"] = {vt::DistributionKind::kNormal, 0.5};
  e.aggregate = vt::EnsembleAggregate::kCvar;
  e.alpha = 0.1;
  spec.ensembles = {e};
  spec.algorithm = vt::ParseAlgorithm(algorithm, "algorithm");
  spec.max_evals = evals;
  spec.threads = threads;
  spec.seed = 1;
  spec.keep_runs = vt::KeepRuns::kNone;

  const auto t0 = std::chrono::steady_clock::now();
  const vt::TuningResult r = vt::RunTuning(spec);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const vt::EnsembleReport& rep = r.ensembles.at(0);
  std::printf("{\"samples\": %d, \"evaluations\": %ld, \"threads\": %d, \"algorithm\": \"%s\", \"wall_s\": %.1f,\n",
              samples, r.evaluations, threads, algorithm.c_str(), wall);
  std::printf(" \"best_objective_cvar\": %.6g, \"baseline_objective_cvar\": %.6g,\n", r.best->objective,
              r.baseline.objective);
  std::printf(" \"best_worst_itae_sum\": %.6g, \"baseline_worst_itae_sum\": %.6g,\n", WorstItaeSum(r.best->scenarios),
              WorstItaeSum(r.baseline.scenarios));
  std::printf(" \"best_worst_sample\": %d, \"held_out_best_cost_max\": %.6g, \"held_out_baseline_cost_max\": %.6g}\n",
              rep.best.worst_index, rep.held_out_best.cost.max, rep.held_out_baseline.cost.max);
  return 0;
}
