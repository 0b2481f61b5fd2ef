#include "pagmo_stage.h"

#include <algorithm>
#include <cmath>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/moead.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/xnes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include "portable_random.h"

namespace vt {
namespace {

/// What the stage's problem does with a request: record it (dry pass) or
/// hand it to the tuning run (real pass).
class Channel {
 public:
  explicit Channel(GenerationEvaluator& evaluator, size_t objectives)
      : evaluator_(evaluator), objectives_(objectives) {}

  void StartDry() {
    dry_ = true;
    position_ = 0;
    misses_.clear();
  }
  void StartReal() {
    dry_ = false;
    calls_ = 0;
  }

  pagmo::vector_double Ask(const pagmo::vector_double& x) {
    ++calls_;
    if (!dry_) return evaluator_.Fitness(x);
    const size_t position = position_++;
    if (auto known = evaluator_.Known(x, position)) return *known;
    if (static_cast<long>(position) < evaluator_.Remaining()) misses_.push_back(x);
    // A guess of "no better than anything": a dependent algorithm then keeps
    // its population, which is what usually happens late in a run.
    return pagmo::vector_double(objectives_, kGuess);
  }

  const std::vector<pagmo::vector_double>& misses() const { return misses_; }
  long calls() const { return calls_; }

 private:
  static constexpr double kGuess = 1e300;
  GenerationEvaluator& evaluator_;
  size_t objectives_;
  bool dry_{false};
  size_t position_{0};
  long calls_{0};
  std::vector<pagmo::vector_double> misses_;
};

/// The unit cube, its points answered by the channel.
struct UnitCubeProblem {
  size_t dimension{1};
  size_t objectives{1};
  Channel* channel{nullptr};

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    pagmo::vector_double clamped(x);
    for (double& v : clamped) v = std::clamp(v, 0.0, 1.0);
    return channel->Ask(clamped);
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(dimension, 0.0), pagmo::vector_double(dimension, 1.0)};
  }
  pagmo::vector_double::size_type get_nobj() const { return objectives; }
};

pagmo::algorithm MakeAlgorithm(Algorithm a, size_t population, unsigned seed) {
  // One generation per evolve call; `memory` keeps the adapted state between calls.
  switch (a) {
    case Algorithm::kPagmoCmaes:
      return pagmo::algorithm{pagmo::cmaes(1, -1, -1, -1, -1, 0.3, 1e-12, 1e-12, true, true, seed)};
    case Algorithm::kPagmoXnes:
      return pagmo::algorithm{pagmo::xnes(1, -1, -1, -1, 0.3, 1e-12, 1e-12, true, true, seed)};
    case Algorithm::kPagmoSade:
      return pagmo::algorithm{pagmo::sade(1, 2, 1, 1e-12, 1e-12, true, seed)};
    case Algorithm::kPagmoPso:
      return pagmo::algorithm{pagmo::pso_gen(1, 0.7298, 2.05, 2.05, 0.5, 5, 2, 4, true, seed)};
    case Algorithm::kPagmoNsga2:
      return pagmo::algorithm{pagmo::nsga2(1, 0.95, 10.0, 0.01, 50.0, seed)};
    case Algorithm::kPagmoMoead:
      return pagmo::algorithm{pagmo::moead(1, "low discrepancy", "tchebycheff",
                                           std::min<size_t>(20, population - 1), 1.0, 0.5, 20.0, 0.9, 2, true, seed)};
    default:
      break;
  }
  throw std::logic_error("not a pagmo algorithm: " + AlgorithmName(a));
}

/// Dry passes until every point of the next generation is known (or the
/// guesses stop paying), simulating the unknown ones in batches.
void PrefetchGeneration(const pagmo::algorithm& algorithm, const pagmo::population& pop, Channel& channel,
                        GenerationEvaluator& evaluator, size_t population) {
  for (size_t round = 0; round <= population; ++round) {
    pagmo::algorithm copy(algorithm);
    channel.StartDry();
    copy.evolve(pop);
    std::vector<pagmo::vector_double> misses = channel.misses();
    if (misses.empty()) return;
    // After the first round only the leading misses are exact requests; the
    // rest rest on guesses, so take no more than the threads can run at once.
    if (round > 0 && misses.size() > static_cast<size_t>(evaluator.Threads())) misses.resize(evaluator.Threads());
    evaluator.Prefetch(misses);
  }
}

}  // namespace

size_t PagmoPopulationSize(Algorithm a, long max_evals) {
  const long root = std::lround(std::sqrt(static_cast<double>(std::max(1L, max_evals))));
  size_t p = static_cast<size_t>(std::clamp(root, 8L, 64L));
  if (a == Algorithm::kPagmoNsga2) p = (p + 3) / 4 * 4;
  return p;
}

bool RunPagmoStage(const PagmoStageOptions& options, GenerationEvaluator& evaluator) {
  const size_t population = PagmoPopulationSize(options.algorithm, options.max_evals);
  Channel channel(evaluator, options.objectives);
  pagmo::problem problem{UnitCubeProblem{options.dimension, options.objectives, &channel}};
  pagmo::population pop(problem, 0u, options.seed);

  std::vector<pagmo::vector_double> first{options.start};
  PortableRandom random(options.seed);
  while (first.size() < population) {
    pagmo::vector_double x(options.dimension);
    for (double& v : x) v = random.Uniform();
    first.push_back(std::move(x));
  }
  std::vector<pagmo::vector_double> unknown;
  for (size_t i = 0; i < first.size() && static_cast<long>(i) < evaluator.Remaining(); ++i) {
    if (!evaluator.Known(first[i], i)) unknown.push_back(first[i]);
  }
  evaluator.Prefetch(unknown);
  channel.StartReal();
  for (const pagmo::vector_double& x : first) pop.push_back(x, pop.get_problem().fitness(x));

  pagmo::algorithm algorithm = MakeAlgorithm(options.algorithm, population, options.seed);
  for (;;) {
    PrefetchGeneration(algorithm, pop, channel, evaluator, population);
    channel.StartReal();
    pop = algorithm.evolve(pop);
    if (channel.calls() == 0) return true;
  }
}

}  // namespace vt
