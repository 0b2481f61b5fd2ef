#pragma once
/// Scenario <-> JSON (docs/scenarios.md), driven by the field table of
/// scenario_fields.h, and the one place that turns a scenario name into a
/// scenario: built-ins first, then the stored scenarios of this thread's
/// lookup (the server installs one per request, the CLI one per --db).
///
/// A scenario object is either complete (no "base": "name" and every required
/// field of the table, the rest at its documented default) or a patch ("base"
/// names a built-in or stored scenario whose fields it overrides). A result
/// whose content differs from its base and that has no "name" of its own is
/// named "<base>~<8 hex digits of its content hash>" and written with
/// "modified": true and "derived_from": "<base>". T, h and settle_time are
/// how a scenario is run, not what it is: they change neither content nor name.
#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/scenario.h"

namespace vt {

using nlohmann::json;

/// A stored scenario by name, or nullopt.
using ScenarioLookup = std::function<std::optional<Scenario>(const std::string& name)>;

/// Installs a lookup of stored scenarios for the calling thread while it lives
/// (nested guards restore the previous one).
class ScopedScenarioLookup {
 public:
  explicit ScopedScenarioLookup(ScenarioLookup lookup);
  ~ScopedScenarioLookup();
  ScopedScenarioLookup(const ScopedScenarioLookup&) = delete;
  ScopedScenarioLookup& operator=(const ScopedScenarioLookup&) = delete;

 private:
  ScenarioLookup previous_;
};

bool IsBuiltinScenario(const std::string& name);
/// The built-in of that name, else the stored one; ConfigError(field) when neither.
Scenario ResolveScenario(const std::string& name, const std::string& field);

/// Every field of the scenario (the reference only with its kind's fields).
json ScenarioToJson(const Scenario& s);
/// A name, a complete object or a patch with "base"; validated (ValidateScenario),
/// errors named by their full path under `field` ("scenario.vessel.m11").
Scenario ScenarioFromJson(const json& j, const std::string& field = "scenario");
/// Applies a patch object (any scenario field; "base" ignored) to s, renaming
/// s as derived when its content changed and the patch gives no name. Not validated.
void ApplyScenarioOverrides(Scenario& s, const json& overrides, const std::string& field);

/// The fields that make a scenario what it is (no name, description, T, h, settle_time).
json ScenarioContent(const Scenario& s);
/// 8 hex digits of FNV-1a over ScenarioContent's text.
std::string ScenarioContentHash(const Scenario& s);
/// "calm" of "calm~1a2b3c4d"; the name itself when it is not derived.
std::string ScenarioRootName(const std::string& name);

}  // namespace vt
