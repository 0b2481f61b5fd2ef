#include "search_space.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "engine/config_error.h"
#include "engine/controller_registry.h"

namespace vt {
namespace {

/// Tolerance, in log-ratio units, below which a constraint counts as met
/// (exp/log round-off of the projection).
constexpr double kFeasibleTolerance = 1e-9;

std::string Trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

}  // namespace

SearchSpace::SearchSpace(std::vector<SearchDimension> dims, ParamMap base, std::vector<RatioConstraint> constraints)
    : dims_(std::move(dims)), base_(std::move(base)), constraints_(std::move(constraints)) {}

ParamMap SearchSpace::ToParams(const double* u) const {
  ParamMap p = base_;
  for (size_t i = 0; i < dims_.size(); ++i) {
    const SearchDimension& d = dims_[i];
    const double ui = std::clamp(u[i], 0.0, 1.0);
    const double v =
        d.log ? std::exp(std::log(d.min) + ui * (std::log(d.max) - std::log(d.min))) : d.min + ui * (d.max - d.min);
    p[d.name] = std::clamp(v, d.min, d.max);
  }
  return p;
}

std::vector<double> SearchSpace::ToUnit(const ParamMap& params) const {
  std::vector<double> u(dims_.size());
  for (size_t i = 0; i < dims_.size(); ++i) {
    const SearchDimension& d = dims_[i];
    const auto it = params.find(d.name);
    const double v = std::clamp(it == params.end() ? base_.at(d.name) : it->second, d.min, d.max);
    u[i] =
        d.log ? (std::log(v) - std::log(d.min)) / (std::log(d.max) - std::log(d.min)) : (v - d.min) / (d.max - d.min);
    u[i] = std::clamp(u[i], 0.0, 1.0);
  }
  return u;
}

ParamMap SearchSpace::Searched(const ParamMap& params) const {
  ParamMap out;
  for (const SearchDimension& d : dims_) out[d.name] = params.at(d.name);
  return out;
}

bool SearchSpace::Searched(const std::string& name, size_t* index) const {
  for (size_t i = 0; i < dims_.size(); ++i) {
    if (dims_[i].name == name) {
      *index = i;
      return true;
    }
  }
  return false;
}

double SearchSpace::ConstraintValue(size_t i, const ParamMap& params) const {
  const RatioConstraint& c = constraints_[i];
  const double log_ratio = std::log(params.at(c.numerator)) - std::log(params.at(c.denominator));
  return c.at_least ? std::log(c.bound) - log_ratio : log_ratio - std::log(c.bound);
}

double SearchSpace::Violation(const ParamMap& params) const {
  double v = 0.0;
  for (size_t i = 0; i < constraints_.size(); ++i) v += std::max(0.0, ConstraintValue(i, params));
  return v;
}

bool SearchSpace::Project(ParamMap& params) const {
  // Alternating projections: exact in one pass when each parameter is in one
  // constraint (a rule's pairs); a few passes settle shared parameters.
  for (int pass = 0; pass < 20 && Violation(params) > kFeasibleTolerance; ++pass) {
    for (size_t i = 0; i < constraints_.size(); ++i) {
      const double deficit = ConstraintValue(i, params);
      if (deficit <= 0.0) continue;
      const RatioConstraint& c = constraints_[i];
      const std::string& up_name = c.at_least ? c.numerator : c.denominator;
      const std::string& down_name = c.at_least ? c.denominator : c.numerator;
      size_t up_i = 0, down_i = 0;
      const bool up_moves = Searched(up_name, &up_i), down_moves = Searched(down_name, &down_i);
      double& up = params[up_name];
      double& down = params[down_name];
      const double share = up_moves && down_moves ? 0.5 : 1.0;
      if (up_moves) up = std::min(up * std::exp(share * deficit), dims_[up_i].max);
      if (down_moves) down = std::max(down * std::exp(-share * deficit), dims_[down_i].min);
      const double rest = ConstraintValue(i, params);
      if (rest > 0.0 && up_moves && up < dims_[up_i].max) up = std::min(up * std::exp(rest), dims_[up_i].max);
      const double last = ConstraintValue(i, params);
      if (last > 0.0 && down_moves) down = std::max(down * std::exp(-last), dims_[down_i].min);
    }
  }
  return Violation(params) <= kFeasibleTolerance;
}

std::vector<RatioConstraint> ParseConstraint(const std::string& text, const ParamSchema& schema,
                                             const std::vector<RatioRule>& rules, const std::string& field) {
  size_t op = text.find(">=");
  bool at_least = true;
  if (op == std::string::npos) {
    op = text.find("<=");
    at_least = false;
  }
  if (op == std::string::npos)
    throw ConfigError(field, "expected 'A/B>=r', 'A/B<=r' or 'RULE>=r' (a rule of the controller), got '" + text + "'");
  const std::string left = Trim(text.substr(0, op)), right = Trim(text.substr(op + 2));
  double bound = 0.0;
  try {
    size_t used = 0;
    bound = std::stod(right, &used);
    if (used != right.size()) throw std::invalid_argument(right);
  } catch (const std::exception&) {
    throw ConfigError(field, "the bound '" + right + "' is not a number");
  }
  if (!std::isfinite(bound) || bound <= 0.0) throw ConfigError(field, "the ratio bound must be a finite number > 0");

  std::vector<std::pair<std::string, std::string>> pairs;
  const auto rule = std::find_if(rules.begin(), rules.end(), [&](const RatioRule& r) { return r.name == left; });
  if (rule != rules.end()) {
    // A rule of the controller's: every pair the schema has (a schema for
    // fewer axes has fewer pairs).
    for (const auto& [num, den] : rule->pairs) {
      if (FindParam(schema, num) != nullptr && FindParam(schema, den) != nullptr) pairs.emplace_back(num, den);
    }
    if (pairs.empty()) throw ConfigError(field, "the rule '" + left + "' names no parameter of this schema");
  } else {
    const auto slash = left.find('/');
    if (slash == std::string::npos) {
      std::string known;
      for (const RatioRule& r : rules) known += " or " + r.name;
      throw ConfigError(field, "unknown rule '" + left + "' (a ratio 'A/B'" + known + ")");
    }
    pairs.emplace_back(Trim(left.substr(0, slash)), Trim(left.substr(slash + 1)));
  }
  std::vector<RatioConstraint> out;
  for (const auto& [num, den] : pairs) {
    for (const std::string& name : {num, den}) {
      if (FindParam(schema, name) == nullptr) throw ConfigError(field, "unknown parameter '" + name + "'");
    }
    if (num == den) throw ConfigError(field, "a ratio needs two different parameters");
    out.push_back({num, den, bound, at_least, text});
  }
  return out;
}

SearchSpace BuildSearchSpace(const TuningSpec& spec, const ParamSchema& schema, const std::vector<RatioRule>& rules) {
  ParamMap base;
  for (const ParamSpec& p : schema) base[p.name] = p.default_value;
  for (const auto& [name, value] : spec.fixed) {
    const ParamSpec* p = FindParam(schema, name);
    if (p == nullptr) throw ConfigError("fixed." + name, "unknown parameter of " + spec.controller);
    RequireFiniteInRange("fixed." + name, value, p->min, p->max);
    base[name] = value;
  }

  std::vector<SearchDimension> dims;
  std::set<std::string> seen;
  if (spec.parameters.empty()) {
    for (const ParamSpec& p : schema) {
      if (!p.tunable || spec.fixed.count(p.name)) continue;
      dims.push_back({p.name, p.min, p.max, p.log_scale && p.min > 0.0});
    }
  }
  for (size_t i = 0; i < spec.parameters.size(); ++i) {
    const ParameterRange& r = spec.parameters[i];
    const std::string f = "parameters[" + std::to_string(i) + "]";
    const ParamSpec* p = FindParam(schema, r.name);
    if (p == nullptr) throw ConfigError(f + ".name", "unknown parameter '" + r.name + "' of " + spec.controller);
    if (spec.fixed.count(r.name)) throw ConfigError(f + ".name", "'" + r.name + "' is also in fixed");
    if (!seen.insert(r.name).second) throw ConfigError(f + ".name", "'" + r.name + "' is listed twice");
    SearchDimension d{r.name, r.min.value_or(p->min), r.max.value_or(p->max),
                      r.scale ? *r.scale == ParamScale::kLog : p->log_scale};
    RequireFiniteInRange(f + ".min", d.min, p->min, p->max);
    RequireFiniteInRange(f + ".max", d.max, p->min, p->max);
    if (d.max <= d.min) throw ConfigError(f + ".max", "must be > min (" + FormatNumber(d.min) + ")");
    if (d.log && d.min <= 0.0) {
      throw ConfigError(r.min ? f + ".min" : f + ".scale", "log scale needs min > 0, got " + FormatNumber(d.min));
    }
    dims.push_back(d);
  }
  if (dims.empty()) throw ConfigError("parameters", "nothing to search: every parameter is fixed or not tunable");

  std::vector<RatioConstraint> constraints;
  for (size_t i = 0; i < spec.constraints.size(); ++i) {
    const std::string f = "constraints[" + std::to_string(i) + "]";
    for (RatioConstraint& c : ParseConstraint(spec.constraints[i], schema, rules, f)) {
      for (const std::string& name : {c.numerator, c.denominator}) {
        const auto d = std::find_if(dims.begin(), dims.end(), [&](const SearchDimension& x) { return x.name == name; });
        const double low = d != dims.end() ? d->min : base[name];
        if (low <= 0.0)
          throw ConfigError(f, "a ratio needs '" + name + "' > 0 over its range (min " + FormatNumber(low) + ")");
      }
      constraints.push_back(std::move(c));
    }
  }
  SearchSpace space(std::move(dims), std::move(base), std::move(constraints));
  ParamMap start = space.base();
  if (!space.Project(start)) {
    throw ConfigError("constraints", "no point within the parameter ranges satisfies every constraint");
  }
  return space;
}

}  // namespace vt
