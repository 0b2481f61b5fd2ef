#pragma once
/// Engine results <-> database rows: how a simulation is stored (scenario,
/// resolved parameters and metrics as JSON via json_io.h, the full vt::Record
/// as the series, VESSELTUNE_VERSION as the engine version), used by the CLI,
/// the HTTP API, compare/reproduce and the tuner's kept runs.
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "db/database.h"
#include "server/codec/json_io.h"

namespace vt {

/// The engine version stamped on stored runs: git describe when this binary
/// was built (version.cpp), or the version the build was given.
const char* EngineVersion();

/// The row for a run (its series views into result.record, which must outlive
/// the NewRun). Status "diverged" when the run diverged, else "done".
db::NewRun MakeNewRun(const Scenario& scenario, const ControllerConfig& config, const SimResult& result,
                      const std::vector<std::string>& tags = {}, const std::string& label = "");

/// Stores the run with its whole record in one transaction; returns its id.
/// `encoding`: lossless (zstd, bit-exact) by default, or float32 (lossy).
int64_t StoreSimulation(db::Database& database, const Scenario& scenario, const ControllerConfig& config,
                        const SimResult& result, const std::vector<std::string>& tags = {},
                        const std::string& label = "",
                        db::SeriesEncoding encoding = db::SeriesEncoding::kZstdFloat64);

/// The run as the API and `runs show --json` present it: id, created_at (ISO),
/// label, tags, scenario (name), controller, params, metrics, itae, itae_sum,
/// engine_version, status, wall_ms, samples, channels; with include_scenario
/// also "scenario_spec", the full scenario object as it ran.
json RunToJson(const db::RunRow& run, bool include_scenario = false);

/// RunToJson(run, include_scenario) plus the members of `extra`, as JSON text:
/// the stored JSON columns (params, metrics, scenario_spec) are copied in as
/// they are when they are valid JSON, rather than parsed into a tree and
/// printed again (that was most of the time of a listing). A column that is
/// not valid JSON is a string, as in RunToJson. Same keys as RunToJson; the
/// bytes are the same for columns this program wrote (compact, sorted keys).
std::string RunToJsonText(const db::RunRow& run, bool include_scenario, const json& extra = json::object());

/// The run's links: self, series, csv.
json RunLinks(int64_t id);

/// The run as the API sends it: RunToJsonText(run, include_scenario) with its
/// "links". This is the text stored beside each run (db/run_text.h).
std::string RunApiText(const db::RunRow& run, bool include_scenario);

/// `options` with RunApiText as the stored run text: every program that opens
/// the file to serve or store runs (the server, the CLI) opens it so.
db::OpenOptions WithRunText(db::OpenOptions options = {});

/// Writes the stored series as CSV (csv_export.h); false when the run does not exist.
bool ExportRunCsv(db::Database& database, int64_t run_id, std::ostream& out);

}  // namespace vt
