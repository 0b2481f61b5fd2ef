#pragma once
/// Scenario <-> JSON (docs/scenarios.md), driven by the field table of
/// scenario_fields.h. A name (or a patch's "base") is resolved by the
/// ScenarioCatalog the caller passes (scenario_catalog.h).
///
/// A scenario object is either complete (no "base": "name" and every required
/// field of the table, the rest at its documented default) or a patch ("base"
/// names a built-in or stored scenario whose fields it overrides). A result
/// whose content differs from its base and that has no "name" of its own is
/// named "<base>~<8 hex digits of its content hash>" and written with
/// "modified": true and "derived_from": "<base>". T, h and settle_time are
/// how a scenario is run, not what it is: they change neither content nor name.
#include <string>

#include <nlohmann/json.hpp>

#include "engine/scenario.h"
#include "server/codec/scenario_catalog.h"

namespace vt {

using nlohmann::json;

bool IsBuiltinScenario(const std::string& name);

/// Every field of the scenario (the reference only with its kind's fields).
json ScenarioToJson(const Scenario& s);
/// A name, a complete object or a patch with "base" (names resolved by
/// `catalog`); validated (ValidateScenario), errors named by their full path
/// under `field` ("scenario.vessel.m11").
Scenario ScenarioFromJson(const json& j, const ScenarioCatalog& catalog, const std::string& field = "scenario");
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
