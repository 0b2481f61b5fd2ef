#pragma once
/// A controller's parameters as data: every parameter has a name, default,
/// bounds, unit and a one-line doc; `tunable` marks those the auto-tuner may
/// search by default. Switches (ablation) are 0/1 parameters with tunable=false.
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace vt {

struct ParamSpec {
  std::string name;
  double default_value{0.0};
  double min{0.0};
  double max{0.0};
  std::string unit;
  std::string doc;
  bool tunable{false};
  bool log_scale{false};  ///< spans decades: the tuner searches log(value)
};

using ParamSchema = std::vector<ParamSpec>;

/// A rule a controller names over its own parameters, which a tuning spec asks
/// for by name ("kinetic_bandwidth_ratio>=3"): numerator / denominator of
/// every pair at least (or at most) the bound the spec gives. The controller
/// knows its rules; the tuner applies any of them without knowing the controller.
struct RatioRule {
  std::string name;
  std::string summary;
  std::vector<std::pair<std::string, std::string>> pairs;  ///< (numerator, denominator)
};

/// Parameter values after validation against a schema: every schema name is present.
class ParamValues {
 public:
  ParamValues() = default;
  /// Defaults from the schema, then `overrides`; throws ConfigError("params.<name>")
  /// for unknown names, non-finite values or values outside the bounds.
  static ParamValues Resolve(const ParamSchema& schema, const std::map<std::string, double>& overrides);

  double Get(const std::string& name) const;
  bool Flag(const std::string& name) const { return Get(name) != 0.0; }
  const std::map<std::string, double>& values() const { return values_; }

 private:
  std::map<std::string, double> values_;
};

const ParamSpec* FindParam(const ParamSchema& schema, const std::string& name);

/// The name of a per-axis parameter: the stem and the axis number, axis 0, 1,
/// 2 (x / surge, y / sway, psi / yaw) ending in 1, 2, 3 ("kp_", 0 -> "kp_1").
/// Every per-axis name of every controller is built here.
std::string AxisParamName(const std::string& stem, int axis);

}  // namespace vt
