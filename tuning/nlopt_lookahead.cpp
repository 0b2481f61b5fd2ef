#include "nlopt_lookahead.h"

#include <algorithm>
#include <cmath>
#include <thread>
#include <utility>

namespace vt {
namespace {

struct DryContext {
  nlopt::opt* opt;
  const DryOracle* oracle;
  size_t want;
  double guess;
  size_t position{0};
  bool off_path{false};
  std::vector<std::vector<double>> misses{};
};

double DryObjective(unsigned n, const double* x, double* grad, void* data) {
  (void)grad;
  auto* ctx = static_cast<DryContext*>(data);
  std::vector<double> point(x, x + n);
  const DryAnswer a = (*ctx->oracle)(ctx->position++, point);
  if (a.off_path) {
    ctx->off_path = true;
    ctx->opt->force_stop();
    return HUGE_VAL;
  }
  if (a.value) return *a.value;
  ctx->misses.push_back(std::move(point));
  if (ctx->misses.size() < ctx->want) return ctx->guess;
  ctx->opt->force_stop();  // enough points: NLopt returns after this evaluation
  return HUGE_VAL;
}

}  // namespace

std::vector<std::vector<double>> DryRun(nlopt::opt opt, std::vector<double> x0, const DryOracle& oracle,
                                        size_t want, double guess, std::optional<unsigned> seed) {
  DryContext ctx{.opt = &opt, .oracle = &oracle, .want = std::max<size_t>(want, 1), .guess = guess};
  std::thread dry([&] {
    try {
      if (seed) nlopt::srand(*seed);
      opt.set_min_objective(&DryObjective, &ctx);
      double f = 0.0;
      opt.optimize(x0, f);
    } catch (...) {
      // Stopped on purpose, converged, or failed on a guess: what was
      // recorded up to there is all the dry run is for.
    }
  });
  dry.join();
  if (ctx.off_path) return {};
  return std::move(ctx.misses);
}

size_t LookaheadDepth::Next(size_t received) {
  if (max_ < 2) return 1;
  const size_t first = std::exchange(first_, 0);
  if (first >= received + 2) {
    in_first_ = true;
    return first - received;
  }
  if (pause_ > 0) {
    --pause_;
    return 1;
  }
  return depth_;
}

void LookaheadDepth::Report(size_t asked, size_t used) {
  if (std::exchange(in_first_, false)) return;  // the known batch says nothing of the guesses
  if (asked < 2) return;
  if (used >= asked) {
    backoff_ = 0;
    if (asked > held_) probe_ = 0;  // deeper than the last fallback, and all used
    if (hold_ > 0) {
      --hold_;
      return;
    }
    depth_ = std::min(2 * depth_, max_);
  } else if (used >= 2) {
    // The guesses held for `used` points (BOBYQA's later steps often come in
    // independent pairs): stay at that depth, and probe deeper only after 1,
    // 3, 7, 15 lookaheads in a row used it whole, instead of doubling at once
    // and simulating the extra points in vain every other lookahead.
    depth_ = std::clamp<size_t>(used, 2, max_);
    held_ = depth_;
    backoff_ = 0;
    probe_ = std::min(probe_ + 1, 4);
    hold_ = (1 << probe_) - 1;
  } else {
    backoff_ = std::min(backoff_ + 1, 4);
    pause_ = (1 << backoff_) - 1;
    depth_ = std::min<size_t>(2, max_);
    hold_ = 0;  // the pause is the wait now; a used guess after it may double
  }
}

size_t MaxLookahead(int threads, size_t tasks) {
  if (threads < 2) return 1;
  const size_t target = 8 * static_cast<size_t>(threads);
  const size_t per = std::max<size_t>(tasks, 1);
  return std::max<size_t>(1, (target + per - 1) / per);
}

}  // namespace vt
