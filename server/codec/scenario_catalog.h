#pragma once
/// The scenarios a name can mean: the built-ins, then the stored scenarios of
/// the catalog's lookup. Every parser that reads a scenario name (a name, or
/// the "base" of a patch) is given one by its caller, as the context it parses
/// in: parsing JSON reaches a database only through a catalog its caller built
/// (the server: one over its database; the CLI: one per --db).
#include <functional>
#include <optional>
#include <string>

#include "engine/scenario.h"

namespace vt {

/// A stored scenario by name, or nullopt.
using ScenarioLookup = std::function<std::optional<Scenario>(const std::string& name)>;

class ScenarioCatalog {
 public:
  /// The built-ins only.
  ScenarioCatalog() = default;
  /// The built-ins, then `stored` (asked only for names that are not built-ins).
  explicit ScenarioCatalog(ScenarioLookup stored) : stored_(std::move(stored)) {}

  /// The built-in of that name, else the stored one; ConfigError(field) when neither.
  Scenario Resolve(const std::string& name, const std::string& field) const;

 private:
  ScenarioLookup stored_;
};

}  // namespace vt
