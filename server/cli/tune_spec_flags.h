#pragma once
/// The flags of `vesseltune tune` that edit the spec it sends to the one
/// tuning request parser: --metric, --weights, --aggregate, --tv-weight (the
/// objective), --fixed K=V and --constraint (repeatable, added to the spec's),
/// an ensemble file as --scenario, and --save-params.
#include <string>

#include "server/cli/args.h"
#include "server/codec/json_io.h"
#include "server/codec/scenario_catalog.h"

namespace vt {

/// The algorithm names for --algorithm's help.
std::string AlgorithmList();
/// The objective flags over the spec's objective.
void ApplyObjectiveFlags(const Args& args, json& j);
/// The objective flags, then --fixed and --constraint added to the spec's.
void ApplySpecFlags(const Args& args, json& j);
/// The flag that set a field of the spec, if a flag did ("" otherwise); a
/// field of the one --scenario FILE is "scenario.FIELD". `spec_constraints`:
/// how many constraints the spec had before the flags.
std::string FlagOf(const Args& args, const std::string& field, size_t spec_constraints);
/// A --scenario value as a spec entry: a name, a scenario file, or an
/// ensemble file ({"ensemble": {...}}, passed on for the spec's parser).
json ScenarioEntryFromValue(const std::string& value, const ScenarioCatalog& scenarios);
/// --save-params FILE: the best parameters keyed by the controller (nothing
/// without the flag; an error when there are none).
void SaveParams(const Args& args, const std::string& controller, const json& best_params);

}  // namespace vt
