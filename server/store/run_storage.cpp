#include "server/store/run_storage.h"

#include "db/run_text.h"
#include "server/codec/csv_export.h"
#include "engine/controller_registry.h"

namespace vt {
namespace {

// Every parameter as the run used it: the defaults derived for its scenario, then the config's values.
json ParamsToJson(const ControllerConfig& config, const Scenario& scenario) {
  json params = ResolveParams(config, scenario).values();
  if (!config.tau_table.empty()) {
    json table = json::array();
    for (const TauSample& s : config.tau_table) table.push_back({s.t, s.tau(0), s.tau(1), s.tau(2)});
    params["tau_table"] = table;
  }
  return params;
}

// JSON text written by this program; a column that does not parse (a foreign
// writer) is shown as its text rather than failing the whole listing.
json ParseStored(const std::string& text) {
  json j = json::parse(text, nullptr, false);
  return j.is_discarded() ? json(text) : j;
}

}  // namespace

db::NewRun MakeNewRun(const Scenario& scenario, const ControllerConfig& config, const SimResult& result,
                      const std::vector<std::string>& tags, const std::string& label) {
  db::NewRun run;
  run.label = label;
  run.tags = tags;
  run.scenario = scenario.name;
  run.scenario_json = ScenarioToJson(scenario).dump();
  run.controller = config.name;
  run.params_json = ParamsToJson(config, scenario).dump();
  run.engine_version = EngineVersion();
  run.status = result.metrics.diverged ? "diverged" : "done";
  run.metrics_json = MetricsToJson(result.metrics).dump();
  run.itae = result.metrics.itae;
  run.wall_ms = result.metrics.wall_ms;
  const Record& record = result.record;
  if (record.samples > 0) {
    for (int c = 0; c < kChannelCount; ++c) {
      run.series.names.emplace_back(ChannelNames()[c]);
      run.series.channels.emplace_back(record[static_cast<Channel>(c)].data(), record.samples);
    }
  }
  return run;
}

int64_t StoreSimulation(db::Database& database, const Scenario& scenario, const ControllerConfig& config,
                        const SimResult& result, const std::vector<std::string>& tags, const std::string& label,
                        db::SeriesEncoding encoding) {
  db::NewRun run = MakeNewRun(scenario, config, result, tags, label);
  run.series_encoding = encoding;
  return database.InsertRun(run);
}

namespace {

// A run's columns other than its stored JSON texts (params, metrics, scenario).
json RunColumnsJson(const db::RunRow& run) {
  return {
      {"id", run.id},
      {"created_at", db::FormatTimeMs(run.created_at_ms)},
      {"label", run.label},
      {"tags", run.tags},
      {"scenario", run.scenario},
      {"controller", run.controller},
      {"itae", run.itae},
      {"itae_sum", run.itae_sum},
      {"engine_version", run.engine_version},
      {"status", run.status},
      {"wall_ms", run.wall_ms},
      {"samples", run.samples},
      {"channels", run.channels},
  };
}

}  // namespace

json RunToJson(const db::RunRow& run, bool include_scenario) {
  json j = RunColumnsJson(run);
  j["params"] = ParseStored(run.params_json);
  j["metrics"] = ParseStored(run.metrics_json);
  if (include_scenario) j["scenario_spec"] = ParseStored(run.scenario_json);
  return j;
}

std::string RunToJsonText(const db::RunRow& run, bool include_scenario, const json& extra) {
  json j = RunColumnsJson(run);
  for (const auto& [key, value] : extra.items()) j[key] = value;
  struct Raw {
    const char* key;
    const std::string* text;
  };
  std::vector<Raw> raw = {{"params", &run.params_json}, {"metrics", &run.metrics_json}};
  if (include_scenario) raw.push_back({"scenario_spec", &run.scenario_json});
  std::vector<const Raw*> spliced;
  for (const Raw& r : raw) {
    // accept() checks without building a tree. A placeholder goes where the
    // text will be; invalid text (a foreign writer) becomes a string.
    if (json::accept(*r.text)) {
      j[r.key] = "\x01";
      spliced.push_back(&r);
    } else {
      j[r.key] = *r.text;
    }
  }
  std::string out = j.dump(-1, ' ', false, json::error_handler_t::replace);
  for (const Raw* r : spliced) {
    // "key":"\u0001" with the key's quotes unescaped occurs only as this
    // member: inside a string value every quote is escaped.
    const std::string marker = std::string("\"") + r->key + "\":\"\\u0001\"";
    const size_t at = out.find(marker);
    if (at == std::string::npos) throw std::logic_error("RunToJsonText: lost placeholder");
    out.replace(at + marker.size() - 8, 8, *r->text);
  }
  return out;
}

json RunLinks(int64_t id) {
  const std::string self = "/api/runs/" + std::to_string(id);
  return {{"self", self}, {"series", self + "/series"}, {"csv", self + ".csv"}};
}

std::string RunApiText(const db::RunRow& run, bool include_scenario) {
  return RunToJsonText(run, include_scenario, {{"links", RunLinks(run.id)}});
}

db::OpenOptions WithRunText(db::OpenOptions options) {
  options.run_text = &RunApiText;
  return options;
}

bool ExportRunCsv(db::Database& database, int64_t run_id, std::ostream& out) {
  const std::optional<db::Series> series = database.GetSeries(run_id);
  if (!series) return false;
  std::vector<std::span<const double>> columns;
  for (const auto& channel : series->channels) columns.emplace_back(channel);
  WriteColumnsCsv(out, series->names, columns);
  return true;
}

}  // namespace vt
