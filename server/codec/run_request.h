#pragma once
/// The body of POST /api/runs (and the shared parts of POST /api/compare)
/// turned into engine inputs, every value validated before anything runs:
/// errors are ConfigError naming the field as the client wrote it
/// ("overrides.h", "scenario.vessel.m11", "params.kp_x", "tags[2]").
#include <string>
#include <vector>

#include "engine/controller.h"
#include "engine/scenario.h"
#include "engine/simulator.h"
#include "server/codec/json_io.h"
#include "server/codec/scenario_catalog.h"
#include "server/codec/step_budget.h"

namespace vt {

struct RunRequest {
  Scenario scenario;
  ControllerConfig controller;
  SimOptions sim;
  std::vector<std::string> tags;
  std::string label;
  /// "storage": {"series": "float32"}: the series stored as float32 (lossy,
  /// docs/storage.md); default "lossless".
  bool series_float32{false};
};

/// body.scenario (a name or an object) with body.overrides applied, validated,
/// and within the budget's steps per run (field "overrides.T", or "scenario.T"
/// when the scenario object set it).
Scenario ScenarioFromRequest(const json& body, const ScenarioCatalog& catalog, const StepBudget& budget);
/// An array of at most 32 strings of 1..64 characters.
std::vector<std::string> TagsFromJson(const json& j, const std::string& field);
/// An optional string of at most 200 characters.
std::string LabelFromJson(const json& j, const std::string& field);
/// An integer in [1, 1000000].
int RecordEveryFromJson(const json& j, const std::string& field);
/// body.storage: {"series": "lossless" | "float32"}; true for float32.
bool SeriesFloat32FromJson(const json& j, const std::string& field);
/// Unknown top-level keys are errors: a typo must not be ignored silently.
void RequireKnownKeys(const json& body, std::initializer_list<const char*> allowed);

/// {"scenario","controller","params","tau_table","overrides","tags","label","record_every","storage"}.
RunRequest ParseRunRequest(const json& body, const ScenarioCatalog& catalog, const StepBudget& budget);

}  // namespace vt
