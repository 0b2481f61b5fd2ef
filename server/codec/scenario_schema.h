#pragma once
/// The JSON Schema (draft 2020-12) of a scenario object, served at
/// GET /api/schemas/scenario.json and generated from the field table of
/// scenario_fields.h, the same table the parser reads with: every field with
/// title, description, default (or examples, when required), bounds and its
/// unit in "x-unit". Properties keep the table's order (an ordered object).
///
/// Without "base" the schema requires what ScenarioFromJson requires; with a
/// base every field is optional. The reference is a oneOf per kind (a const
/// "kind" each) in $defs/reference; a patch of the base's reference is
/// $defs/reference_patch. Disturbance components add up, so they are
/// properties side by side, not a oneOf.
#include <nlohmann/json.hpp>

namespace vt {

nlohmann::ordered_json ScenarioJsonSchema();

}  // namespace vt
