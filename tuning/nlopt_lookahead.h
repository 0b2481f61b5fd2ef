#pragma once
/// Several points of an NLopt stage simulated at once, although NLopt asks for
/// one at a time.
///
/// NLopt's algorithms are deterministic given the values they receive (the
/// stochastic ones given their seed too), so rerunning a stage from its start
/// point on the values it has already received follows the real run's path
/// exactly up to its next request. A dry run does that, then keeps going on a
/// guessed value ("no better than the worst so far") for every unknown point
/// and records the points asked for. Those that do not depend on the
/// guesses are exact future requests: DIRECT's trisection points of one
/// iteration, BOBYQA's 2n + 1 points of its first model, a population
/// algorithm's generation. The caller simulates the recorded points together;
/// the real run then finds them, and a guessed point it never asks for is
/// dropped, not counted. Every value NLopt sees is still exact and in request
/// order, so the result does not depend on how many points were simulated at
/// once (LookaheadDepth, from the thread count) — only the speed does.
///
/// The dry run runs on a thread of its own: Debian's libnlopt keeps its random
/// state per thread, so seeding it there leaves the real run's state alone.
#include <cstddef>
#include <functional>
#include <nlopt.hpp>
#include <optional>
#include <vector>

namespace vt {

/// What the dry run is told about its request number `position` (counted from
/// the stage's start): the value, "unknown" (nullopt), or that the request is
/// not the one the real run made there (the dry run then stops and records
/// nothing).
struct DryAnswer {
  std::optional<double> value;
  bool off_path{false};
};
using DryOracle = std::function<DryAnswer(size_t position, const std::vector<double>& x)>;

/// Runs `opt` (configured as the real stage; its objective is replaced) from
/// x0 until `want` unknown points were asked for or it stops, answering
/// unknown ones with `guess`. Returns those points in request order, or none
/// if the path left the real run's. `seed`: nlopt::srand on the dry run's
/// thread first (the stochastic algorithms).
std::vector<std::vector<double>> DryRun(nlopt::opt opt, std::vector<double> x0, const DryOracle& oracle,
                                        size_t want, double guess, std::optional<unsigned> seed);

/// How many points a lookahead asks the dry run for. Doubles (up to `max`)
/// while every guessed point turned out to be asked for; falls back to what
/// was used when some were not, and stays there for 1, 3, 7, 15 wholly used
/// lookaheads in a row (counted from the last time a deeper one was wholly
/// used) before doubling again; when none was used (a local method whose
/// every step depends on the last value), simulates single points for 1, 3,
/// 7, 15 lookaheads in a row before guessing again, so little is simulated in
/// vain.
///
/// `first`: a stage whose first `first` points are known not to depend on
/// each other's values (BOBYQA's 2n + 1 points of its first model) asks for
/// all of them it has not received yet at once, past `max` if need be, then
/// starts at 2.
class LookaheadDepth {
 public:
  explicit LookaheadDepth(size_t max, size_t first = 0)
      : max_(max < 1 ? 1 : max), depth_(max_ < 2 ? max_ : 2), first_(first) {}
  /// `received`: the points the stage has had answered so far.
  size_t Next(size_t received = 0);
  /// The last lookahead simulated `asked` points, of which the real run used `used`.
  void Report(size_t asked, size_t used);
  size_t max() const { return max_; }

 private:
  size_t max_;
  size_t depth_;
  size_t first_;
  bool in_first_{false};
  int backoff_{0};
  int pause_{0};
  int probe_{0};    ///< fallbacks in a row without a deeper lookahead wholly used
  int hold_{0};     ///< wholly used lookaheads to wait before doubling again
  size_t held_{0};  ///< the depth of the last fallback
};

/// The depth that keeps `threads` busy when an evaluation is `tasks`
/// simulations: about eight tasks per thread per batch, one point when a
/// single point already fills the threads (or there is one thread).
size_t MaxLookahead(int threads, size_t tasks);

}  // namespace vt
