#include "pagmo_optimizer.h"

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
#include <stdexcept>

#include "portable_random.h"

namespace vt {
namespace {

/// Answers the stage's problem: a generation's requests told so far, then
/// (dry pass) what the board knows, else a guess.
class RequestChannel {
 public:
  explicit RequestChannel(size_t objectives) : objectives_(objectives) {}

  void StartDry(PointBoard& board) {
    board_ = &board;
    dry_ = true;
    position_ = 0;
    requests_.clear();
    misses_.clear();
    first_unknown_.reset();
  }
  void StartReal() {
    dry_ = false;
    position_ = 0;
    off_path_ = false;
  }
  /// The told evaluations of the generation so far, in request order.
  void Tell(const Point& x, pagmo::vector_double f) {
    told_x_.push_back(x);
    told_f_.push_back(std::move(f));
  }
  void ClearTold() {
    told_x_.clear();
    told_f_.clear();
  }

  pagmo::vector_double Answer(const pagmo::vector_double& x) {
    const size_t position = position_++;
    if (position < told_x_.size()) {
      off_path_ = off_path_ || x != told_x_[position];
      return told_f_[position];
    }
    if (!dry_) {
      off_path_ = true;
      return pagmo::vector_double(objectives_, kGuess);
    }
    const size_t later = position - told_x_.size();
    requests_.push_back(x);
    if (auto known = board_->KnownVector(x, later)) return *known;
    if (!first_unknown_) first_unknown_ = requests_.size() - 1;
    if (static_cast<long>(later) < board_->Remaining()) misses_.push_back(x);
    // A guess of "no better than anything": a dependent algorithm then keeps
    // its population, which is what usually happens late in a run.
    return pagmo::vector_double(objectives_, kGuess);
  }

  /// Dry pass: the requests past the told ones, the first unknown among them, and the unknown ones within the budget.
  const std::vector<Point>& requests() const { return requests_; }
  std::optional<size_t> first_unknown() const { return first_unknown_; }
  std::vector<Point>& misses() { return misses_; }
  size_t calls() const { return position_; }
  /// Real pass: a request was not the one told there (the passes disagree).
  bool off_path() const { return off_path_; }

 private:
  static constexpr double kGuess = 1e300;
  size_t objectives_;
  PointBoard* board_{nullptr};
  bool dry_{false};
  size_t position_{0};
  bool off_path_{false};
  std::vector<Point> told_x_;
  std::vector<pagmo::vector_double> told_f_;
  std::vector<Point> requests_;
  std::optional<size_t> first_unknown_;
  std::vector<Point> misses_;
};

/// The unit cube, its points answered by the channel.
struct UnitCubeProblem {
  size_t dimension{1};
  size_t objectives{1};
  RequestChannel* channel{nullptr};

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    pagmo::vector_double clamped(x);
    for (double& v : clamped) v = std::clamp(v, 0.0, 1.0);
    return channel->Answer(clamped);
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

/// The defaults plus population - 1 points drawn uniformly in the unit cube.
std::vector<Point> FirstGeneration(const PagmoStageOptions& options, size_t population) {
  std::vector<Point> first{options.start};
  PortableRandom random(options.seed);
  while (first.size() < population) {
    Point x(options.dimension);
    for (double& v : x) v = random.Uniform();
    first.push_back(std::move(x));
  }
  return first;
}

}  // namespace

size_t PagmoPopulationSize(Algorithm a, long max_evals) {
  const long root = std::lround(std::sqrt(static_cast<double>(std::max(1L, max_evals))));
  size_t p = static_cast<size_t>(std::clamp(root, 8L, 64L));
  if (a == Algorithm::kPagmoNsga2) p = (p + 3) / 4 * 4;
  return p;
}

struct PagmoOptimizer::State {
  State(const PagmoStageOptions& o, const CandidateRecords& r)
      : options(o),
        records(r),
        population(PagmoPopulationSize(o.algorithm, o.max_evals)),
        channel(o.objectives),
        pop(pagmo::problem{UnitCubeProblem{o.dimension, o.objectives, &channel}}, 0u, o.seed),
        first(FirstGeneration(o, population)),
        algorithm(MakeAlgorithm(o.algorithm, population, o.seed)) {}

  std::optional<Batch> AskFirst(PointBoard& board) const {
    Batch batch{.points = first};
    for (size_t i = 0; i < first.size() && static_cast<long>(i) < board.Remaining(); ++i) {
      if (!board.KnownVector(first[i], i)) batch.ahead.push_back(first[i]);
    }
    return batch;
  }

  /// One dry pass over the next generation; nullopt when it asks for nothing (converged).
  std::optional<Batch> AskGeneration(PointBoard& board) {
    for (;;) {
      pagmo::algorithm copy(algorithm);
      channel.StartDry(board);
      copy.evolve(pop);
      if (channel.calls() == 0) return std::nullopt;
      if (channel.requests().empty()) {  // the whole generation is told: evolve it for real
        Evolve();
        continue;
      }
      const std::optional<size_t> unknown = channel.first_unknown();
      complete = !unknown;
      const std::vector<Point>& requests = channel.requests();
      Batch batch;
      batch.points.assign(requests.begin(), unknown ? requests.begin() + static_cast<long>(*unknown) + 1 : requests.end());
      // After the first round only the leading misses are exact requests; the
      // rest rest on guesses, so take no more than the threads can run at once.
      std::vector<Point>& misses = channel.misses();
      if (round > 0 && misses.size() > static_cast<size_t>(options.threads)) misses.resize(options.threads);
      if (round <= population) batch.ahead = std::move(misses);
      ++round;
      return batch;
    }
  }

  void Evolve() {
    channel.StartReal();
    pop = algorithm.evolve(pop);
    if (channel.off_path()) throw std::logic_error("the real pass left the dry pass's path");
    channel.ClearTold();
    round = 0;
    complete = false;
  }

  PagmoStageOptions options;
  const CandidateRecords& records;
  size_t population;
  RequestChannel channel;
  pagmo::population pop;
  std::vector<Point> first;  ///< the first generation, until it is told
  pagmo::algorithm algorithm;
  bool seeded{false};    ///< the first generation is in the population
  bool complete{false};  ///< the last Ask's points end the generation
  size_t round{0};       ///< dry rounds of this generation
};

namespace {

/// pagmo's errors, named by the algorithm.
template <class F>
auto Named(Algorithm a, F&& f) {
  try {
    return f();
  } catch (const std::exception& e) {
    throw std::runtime_error(AlgorithmName(a) + ": " + e.what());
  }
}

}  // namespace

PagmoOptimizer::PagmoOptimizer(const PagmoStageOptions& options, const CandidateRecords& records)
    : state_(Named(options.algorithm, [&] { return std::make_unique<State>(options, records); })) {}

PagmoOptimizer::~PagmoOptimizer() = default;

std::optional<Batch> PagmoOptimizer::Ask(PointBoard& board) {
  State& s = *state_;
  if (!s.seeded) return s.AskFirst(board);
  std::optional<Batch> batch = Named(s.options.algorithm, [&] { return s.AskGeneration(board); });
  if (!batch) converged_ = true;
  return batch;
}

void PagmoOptimizer::Tell(std::span<const Told> told) {
  State& s = *state_;
  if (!s.seeded) {
    for (size_t i = 0; i < told.size(); ++i) s.channel.Tell(s.first[i], s.records.SearchVector(told[i].record));
    s.channel.StartReal();
    Named(s.options.algorithm, [&] {
      for (Point& x : s.first) s.pop.push_back(x, s.pop.get_problem().fitness(x));
    });
    s.channel.ClearTold();
    s.first.clear();
    s.seeded = true;
    return;
  }
  const std::vector<Point>& requests = s.channel.requests();
  for (size_t i = 0; i < told.size(); ++i) s.channel.Tell(requests[i], s.records.SearchVector(told[i].record));
  if (s.complete) Named(s.options.algorithm, [&] { s.Evolve(); });
}

}  // namespace vt
