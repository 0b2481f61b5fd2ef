#pragma once
/// The body of POST /api/compare and the comparison it answers with (also
/// GET /api/comparisons/ID): JSON shapes only; the runs are read and their
/// ratios computed by the store (server/store/comparison_answer.h).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/controller.h"
#include "engine/scenario.h"
#include "engine/simulator.h"
#include "server/codec/json_io.h"
#include "server/codec/scenario_catalog.h"
#include "server/codec/step_budget.h"

namespace vt {

inline constexpr size_t kMaxComparedControllers = 8;

struct CompareRequest {
  Scenario scenario;
  std::vector<ControllerConfig> controllers;  ///< each validated for the scenario
  SimOptions sim;
  std::vector<std::string> tags;
  std::string label;
};

/// {"scenario","controllers","params","overrides","tags","label","record_every"},
/// every controller's configuration validated before anything runs (errors
/// name the entry: "controllers[1]", "params.pid.kp").
CompareRequest ParseCompareRequest(const json& body, const ScenarioCatalog& catalog, const StepBudget& budget);

/// One compared run as the answer's table shows it.
struct ComparedRun {
  int64_t id{0};
  std::string controller;
  std::string status;
  std::array<double, 3> itae{};
  double itae_sum{0.0};
  std::string metrics_json;  ///< as stored (a string in the answer when it is not JSON)
  json ratio_to_best;        ///< each metric's ratio to the best compared run (1 = best)
};

/// The comparison: id, created_at, label, scenario (from the stored spec),
/// run_ids, table (per run: controller, status, itae, itae_sum,
/// itae_ratio_to_best, ratio_to_best, metrics, links) and links.
json ComparisonJson(int64_t id, const std::string& created_at, const std::string& label, const std::string& spec_json,
                    const std::vector<ComparedRun>& runs);

}  // namespace vt
