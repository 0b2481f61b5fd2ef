#pragma once
/// One NLopt stage's optimiser, configured but for its objective: the real
/// run and every dry run of a lookahead are made by the same function, so
/// they take the same path. Bounds are the unit cube; a local algorithm stops
/// at xtol_abs 1e-7 and starts with a step of 0.1 (0.05 from the best point);
/// with `native_constraints` NLopt gets the ratio constraints as inequality
/// constraints.
#include <cstddef>
#include <exception>
#include <nlopt.hpp>
#include <vector>

#include "search_space.h"
#include "tuning_spec.h"

namespace vt {

nlopt::algorithm NloptAlgorithm(Algorithm a);

/// Whether NLopt stopped on its own tolerance or target (not a stop, not its maxeval).
bool NloptConverged(nlopt::result r);

/// Throws std::runtime_error "NLopt ALGORITHM: what" for an error an optimiser's run ended with.
[[noreturn]] void ThrowNloptError(const std::exception_ptr& error, Algorithm algorithm);

struct NloptStageSettings {
  Algorithm algorithm{Algorithm::kBobyqa};
  long maxeval{1};
  bool native_constraints{false};
  bool from_best{false};
};

class NloptSetup {
 public:
  NloptSetup(const SearchSpace& space, NloptStageSettings settings);
  NloptSetup(const NloptSetup&) = delete;  // the optimisers it makes point at its constraints
  NloptSetup& operator=(const NloptSetup&) = delete;

  nlopt::opt Make() const;
  const NloptStageSettings& settings() const { return settings_; }

 private:
  struct ConstraintContext {
    const SearchSpace* space;
    size_t index;
  };
  static double ConstraintTrampoline(unsigned n, const double* x, double* grad, void* data);

  const SearchSpace& space_;
  NloptStageSettings settings_;
  std::vector<ConstraintContext> constraints_;
};

}  // namespace vt
