#pragma once
/// The space NLopt searches: the unit box [0, 1]^n, one coordinate per searched
/// parameter (fixed parameters are left out of the vector altogether: NLopt
/// 2.7.1 ignores force_stop when a lower bound equals its upper bound).
///   linear:  p = min + u (max - min)
///   log:     p = exp(log min + u (log max - log min))   (gains spanning decades)
/// Ratio constraints p_a / p_b >= r (or <= r): written out, or a rule a
/// controller names in its registry entry (kinetic_bandwidth_ratio, the paper's
/// tuning rule of section V.A), which the tuner applies without knowing the
/// controller.
#include <map>
#include <string>
#include <vector>

#include "engine/param_schema.h"
#include "tuning_spec.h"

namespace vt {

struct SearchDimension {
  std::string name;
  double min{0.0};
  double max{1.0};
  bool log{false};
};

/// p_numerator / p_denominator >= bound (at_least) or <= bound.
struct RatioConstraint {
  std::string numerator;
  std::string denominator;
  double bound{1.0};
  bool at_least{true};
  std::string text;  ///< as written in the spec, for messages
};

using ParamMap = std::map<std::string, double>;

class SearchSpace {
 public:
  /// `base` holds every parameter of the schema (defaults, then fixed values).
  SearchSpace() = default;
  SearchSpace(std::vector<SearchDimension> dims, ParamMap base, std::vector<RatioConstraint> constraints);

  size_t size() const { return dims_.size(); }
  const std::vector<SearchDimension>& dimensions() const { return dims_; }
  const std::vector<RatioConstraint>& constraints() const { return constraints_; }
  const ParamMap& base() const { return base_; }

  /// Every parameter: the base with the searched ones taken from u (clamped to [0, 1]).
  ParamMap ToParams(const double* u) const;
  /// The unit coordinates of the searched parameters in `params` (clamped to the box).
  std::vector<double> ToUnit(const ParamMap& params) const;
  /// Only the searched parameters of a full map.
  ParamMap Searched(const ParamMap& params) const;

  /// NLopt's form of constraint i: c(p) <= 0 when satisfied, in log-ratio units
  /// (c = log r - log(p_a / p_b) for >=).
  double ConstraintValue(size_t i, const ParamMap& params) const;
  /// Sum of the positive constraint values; 0 when feasible.
  double Violation(const ParamMap& params) const;
  /// The nearest feasible point in log-ratio space that the box allows (each
  /// violated ratio closed half by either side, then by the side that can
  /// still move); returns false when the box leaves no feasible point near it.
  bool Project(ParamMap& params) const;

 private:
  bool Searched(const std::string& name, size_t* index) const;

  std::vector<SearchDimension> dims_;
  ParamMap base_;
  std::vector<RatioConstraint> constraints_;
};

/// Builds the space from a validated spec, the controller's schema and its
/// named rules; throws ConfigError naming "parameters[2].min",
/// "fixed.omega_11", "constraints[0]"...
SearchSpace BuildSearchSpace(const TuningSpec& spec, const ParamSchema& schema,
                             const std::vector<RatioRule>& rules = {});

/// Parses one constraint: "A/B>=r", "A/B<=r" or one of the controller's rules
/// by name ("kinetic_bandwidth_ratio>=r": one ratio per pair of the rule whose
/// parameters the schema has).
std::vector<RatioConstraint> ParseConstraint(const std::string& text, const ParamSchema& schema,
                                             const std::vector<RatioRule>& rules, const std::string& field);

}  // namespace vt
