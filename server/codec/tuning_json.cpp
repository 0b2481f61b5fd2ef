#include "server/codec/tuning_json.h"

#include <cmath>
#include <limits>
#include <tuple>

#include "engine/config_error.h"
#include "server/codec/ensemble_json.h"

namespace vt {
namespace {

void RequireObject(const json& j, const std::string& field) {
  if (!j.is_object()) throw ConfigError(field, std::string("must be an object, got ") + j.type_name());
}

std::string StringField(const json& j, const std::string& field) {
  if (!j.is_string()) throw ConfigError(field, std::string("must be a string, got ") + j.type_name());
  return j.get<std::string>();
}

bool BoolField(const json& j, const std::string& field) {
  if (!j.is_boolean()) throw ConfigError(field, std::string("must be true or false, got ") + j.type_name());
  return j.get<bool>();
}

long IntegerField(const json& j, const std::string& field, long lo, long hi) {
  const double v = NumberFromJson(j, field);
  if (v != std::floor(v) || v < static_cast<double>(lo) || v > static_cast<double>(hi)) {
    throw ConfigError(
        field, "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + j.dump());
  }
  return static_cast<long>(v);
}

ParamScale ScaleFromJson(const json& j, const std::string& field) {
  const std::string s = StringField(j, field);
  if (s == "log") return ParamScale::kLog;
  if (s == "linear") return ParamScale::kLinear;
  throw ConfigError(field, "must be \"log\" or \"linear\", got \"" + s + "\"");
}

ParameterRange RangeFromJson(const json& j, const std::string& field) {
  ParameterRange r;
  if (j.is_string()) {
    r.name = j.get<std::string>();
    return r;
  }
  RequireObject(j, field);
  if (!j.contains("name")) throw ConfigError(field + ".name", "is required");
  for (const auto& [key, value] : j.items()) {
    const std::string f = field + "." + key;
    if (key == "name")
      r.name = StringField(value, f);
    else if (key == "min")
      r.min = NumberFromJson(value, f);
    else if (key == "max")
      r.max = NumberFromJson(value, f);
    else if (key == "scale")
      r.scale = ScaleFromJson(value, f);
    else
      throw ConfigError(f, "unknown field");
  }
  return r;
}

std::array<double, 3> WeightsFromJson(const json& j, const std::string& field) {
  if (!j.is_array() || j.size() != 3) throw ConfigError(field, "must be an array of 3 numbers (x, y, psi)");
  std::array<double, 3> w{};
  for (size_t i = 0; i < 3; ++i) w[i] = NumberFromJson(j[i], field + "[" + std::to_string(i) + "]");
  return w;
}

ObjectiveTerm TermFromJson(const json& j, const std::string& field) {
  RequireObject(j, field);
  if (!j.contains("metric")) throw ConfigError(field + ".metric", "is required");
  ObjectiveTerm t;
  for (const auto& [key, value] : j.items()) {
    const std::string f = field + "." + key;
    if (key == "metric")
      t.metric = StringField(value, f);
    else if (key == "weights")
      t.weights = WeightsFromJson(value, f);
    else
      throw ConfigError(f, "unknown field (known: metric, weights)");
  }
  return t;
}

ObjectiveSpec ObjectiveFromJson(const json& j, const std::string& field) {
  RequireObject(j, field);
  ObjectiveSpec o;
  for (const auto& [key, value] : j.items()) {
    const std::string f = field + "." + key;
    if (key == "metric") {
      o.metric = StringField(value, f);
    } else if (key == "weights") {
      o.weights = WeightsFromJson(value, f);
    } else if (key == "aggregate") {
      const std::string a = StringField(value, f);
      if (a == "sum")
        o.aggregate = Aggregate::kSum;
      else if (a == "max")
        o.aggregate = Aggregate::kMax;
      else
        throw ConfigError(f, "must be \"sum\" or \"max\", got \"" + a + "\"");
    } else if (key == "effort_weight") {
      o.effort_weight = NumberFromJson(value, f);
    } else if (key == "saturation_weight") {
      o.saturation_weight = NumberFromJson(value, f);
    } else if (key == "tv_weight") {
      o.tv_weight = NumberFromJson(value, f);
    } else if (key == "scenario_weights") {
      if (!value.is_array()) throw ConfigError(f, "must be an array of numbers, one per plain scenario");
      for (size_t i = 0; i < value.size(); ++i) {
        o.scenario_weights.push_back(NumberFromJson(value[i], f + "[" + std::to_string(i) + "]"));
      }
    } else {
      throw ConfigError(f, "unknown field");
    }
  }
  return o;
}

KeepRuns KeepRunsFromJson(const json& j, const std::string& field) {
  const std::string s = StringField(j, field);
  if (s == "best") return KeepRuns::kBest;
  if (s == "all") return KeepRuns::kAll;
  if (s == "none") return KeepRuns::kNone;
  throw ConfigError(field, "must be \"best\", \"all\" or \"none\", got \"" + s + "\"");
}

const char* KeepRunsName(KeepRuns k) { return k == KeepRuns::kAll ? "all" : k == KeepRuns::kNone ? "none" : "best"; }

json ScenarioSpecToJson(const Scenario& s) {
  const json full = ScenarioToJson(s);
  try {
    if (ScenarioToJson(FindScenario(s.name)) == full) return s.name;
  } catch (const ConfigError&) {
    // Not a built-in name: the whole object below.
  }
  return full;
}

json ParamsToJson(const ParamMap& p) {
  json j = json::object();
  for (const auto& [k, v] : p) j[k] = v;
  return j;
}

ParamMap ParamsFromStored(const json& j) {
  ParamMap p;
  if (!j.is_object()) return p;
  for (const auto& [k, v] : j.items()) p[k] = v.is_number() ? v.get<double>() : std::nan("");
  return p;
}

}  // namespace

namespace {

/// Where each plain scenario and each ensemble sat in the JSON `scenarios`
/// array, so that the spec's errors ("ensembles[1].vary") name the JSON path.
struct EntryPositions {
  std::vector<size_t> scenarios, ensembles;
};

TuningSpec ParseSpec(const json& j, const ScenarioCatalog& catalog, EntryPositions* positions);

/// "scenarios[i]..." / "ensembles[k]..." of the spec as the JSON entry's path.
std::string JsonPath(const std::string& field, const EntryPositions& p) {
  for (const auto& [prefix, list, suffix] :
       {std::tuple{"scenarios[", &p.scenarios, ""}, std::tuple{"ensembles[", &p.ensembles, ".ensemble"}}) {
    const std::string pre = prefix;
    if (field.rfind(pre, 0) != 0) continue;
    const size_t close = field.find(']');
    if (close == std::string::npos) return field;
    const size_t index = std::stoul(field.substr(pre.size(), close - pre.size()));
    if (index >= list->size()) return field;
    return "scenarios[" + std::to_string((*list)[index]) + "]" + suffix + field.substr(close + 1);
  }
  return field;
}

}  // namespace

TuningSpec TuningSpecFromJson(const json& j, const ScenarioCatalog& catalog) { return ParseSpec(j, catalog, nullptr); }

namespace {

TuningSpec ParseSpec(const json& j, const ScenarioCatalog& catalog, EntryPositions* positions) {
  RequireObject(j, "spec");
  TuningSpec spec;
  if (!j.contains("controller")) throw ConfigError("controller", "is required");
  if (!j.contains("scenarios")) throw ConfigError("scenarios", "is required (names or scenario objects)");
  for (const auto& [key, value] : j.items()) {
    if (key == "controller") {
      spec.controller = StringField(value, key);
    } else if (key == "scenarios") {
      if (!value.is_array()) throw ConfigError(key, "must be an array of scenario names or objects");
      for (size_t i = 0; i < value.size(); ++i) {
        const std::string f = "scenarios[" + std::to_string(i) + "]";
        if (value[i].is_object() && value[i].contains("ensemble")) {
          if (value[i].size() != 1) throw ConfigError(f, "an ensemble entry has the one field \"ensemble\"");
          spec.ensembles.push_back(EnsembleFromJson(value[i]["ensemble"], catalog, f + ".ensemble"));
          if (positions) positions->ensembles.push_back(i);
          continue;
        }
        if (positions) positions->scenarios.push_back(i);
        try {
          spec.scenarios.push_back(ScenarioFromJson(value[i], catalog, f));
        } catch (const ConfigError& e) {
          throw ConfigError(e.field() == "scenario" ? f : e.field(), e.message());
        }
      }
    } else if (key == "parameters") {
      if (!value.is_array()) throw ConfigError(key, "must be an array of {name, min, max, scale}");
      for (size_t i = 0; i < value.size(); ++i) {
        spec.parameters.push_back(RangeFromJson(value[i], "parameters[" + std::to_string(i) + "]"));
      }
    } else if (key == "fixed") {
      spec.fixed = ParamsFromJson(value, "fixed");
    } else if (key == "objective") {
      spec.objective = ObjectiveFromJson(value, key);
    } else if (key == "objectives") {
      if (!value.is_array()) throw ConfigError(key, "must be an array of {metric, weights}");
      for (size_t i = 0; i < value.size(); ++i) {
        spec.objectives.push_back(TermFromJson(value[i], "objectives[" + std::to_string(i) + "]"));
      }
    } else if (key == "constraints") {
      if (!value.is_array()) throw ConfigError(key, "must be an array of strings");
      for (size_t i = 0; i < value.size(); ++i) {
        spec.constraints.push_back(StringField(value[i], "constraints[" + std::to_string(i) + "]"));
      }
    } else if (key == "algorithm") {
      spec.algorithm = ParseAlgorithm(StringField(value, key), key);
    } else if (key == "local_refine") {
      spec.local_refine = BoolField(value, key);
    } else if (key == "local_starts") {
      spec.local_starts = static_cast<int>(IntegerField(value, key, 1, kMaxLocalStarts));
    } else if (key == "max_evals") {
      spec.max_evals = IntegerField(value, key, 1, kMaxTuningEvals);
    } else if (key == "max_seconds") {
      spec.max_seconds = NumberFromJson(value, key);
    } else if (key == "seed") {
      spec.seed = static_cast<unsigned>(IntegerField(value, key, 0, std::numeric_limits<unsigned>::max()));
    } else if (key == "threads") {
      spec.threads = static_cast<int>(IntegerField(value, key, 1, kMaxTuningThreads));
    } else if (key == "keep_runs") {
      spec.keep_runs = KeepRunsFromJson(value, key);
    } else {
      throw ConfigError(key, "unknown field");
    }
  }
  return spec;
}

}  // namespace

ResolvedTuning ResolvedTuningFromJson(const json& j, const ScenarioCatalog& catalog) {
  EntryPositions positions;
  TuningSpec spec = ParseSpec(j, catalog, &positions);
  try {
    return ResolveTuning(std::move(spec));
  } catch (const ConfigError& e) {
    throw ConfigError(JsonPath(e.field(), positions), e.message());
  }
}

json TuningSpecToJson(const TuningSpec& spec) {
  json scenarios = json::array();
  for (const Scenario& s : spec.scenarios) scenarios.push_back(ScenarioSpecToJson(s));
  // The ensembles follow the plain scenarios, as they are evaluated.
  for (const ScenarioEnsemble& e : spec.ensembles) scenarios.push_back({{"ensemble", EnsembleToJson(e)}});
  json objectives = json::array();
  for (const ObjectiveTerm& t : spec.objectives) {
    objectives.push_back({{"metric", t.metric}, {"weights", AxisToJson(t.weights)}});
  }
  json parameters = json::array();
  for (const ParameterRange& r : spec.parameters) {
    json p = {{"name", r.name}};
    if (r.min) p["min"] = *r.min;
    if (r.max) p["max"] = *r.max;
    if (r.scale) p["scale"] = *r.scale == ParamScale::kLog ? "log" : "linear";
    parameters.push_back(p);
  }
  const ObjectiveSpec& o = spec.objective;
  return {
      {"controller", spec.controller},
      {"scenarios", scenarios},
      {"parameters", parameters},
      {"fixed", ParamsToJson(spec.fixed)},
      {"objective",
       {{"metric", o.metric},
        {"weights", AxisToJson(o.weights)},
        {"aggregate", o.aggregate == Aggregate::kMax ? "max" : "sum"},
        {"effort_weight", o.effort_weight},
        {"saturation_weight", o.saturation_weight},
        {"tv_weight", o.tv_weight},
        {"scenario_weights", o.scenario_weights}}},
      {"objectives", objectives},
      {"constraints", spec.constraints},
      {"algorithm", AlgorithmName(spec.algorithm)},
      {"local_refine", spec.local_refine},
      {"local_starts", spec.local_starts},
      {"max_evals", spec.max_evals},
      {"max_seconds", spec.max_seconds},
      {"seed", spec.seed},
      {"threads", spec.threads},
      {"keep_runs", KeepRunsName(spec.keep_runs)},
  };
}

json EvaluationToJson(const EvaluationRecord& e) {
  json scenarios = json::array();
  for (const ScenarioOutcome& s : e.scenarios) {
    scenarios.push_back({{"scenario", s.scenario}, {"cost", s.cost}, {"metrics", MetricsToJson(s.metrics)}});
  }
  json j = {{"index", e.index},
            {"stage", e.stage},
            {"params", ParamsToJson(e.params)},
            {"objective", e.objective},
            {"search_value", e.search_value},
            {"feasible", e.feasible},
            {"diverged", e.diverged},
            {"seconds", e.seconds},
            {"best_index", e.best_index},
            {"best_objective", e.best_objective},
            {"scenarios", scenarios}};
  if (!e.requested.empty()) j["requested"] = ParamsToJson(e.requested);
  return j;
}

EvaluationRecord EvaluationFromJson(const json& j) {
  EvaluationRecord e;
  e.index = j.value("index", 0L);
  e.stage = j.value("stage", std::string());
  if (j.contains("params")) e.params = ParamsFromStored(j["params"]);
  if (j.contains("requested")) e.requested = ParamsFromStored(j["requested"]);
  e.objective = j.value("objective", 0.0);
  e.search_value = j.value("search_value", e.objective);
  e.feasible = j.value("feasible", true);
  e.diverged = j.value("diverged", false);
  e.seconds = j.value("seconds", 0.0);
  e.best_index = j.value("best_index", -1L);
  e.best_objective = j.value("best_objective", e.objective);
  if (j.contains("scenarios") && j["scenarios"].is_array()) {
    for (const json& s : j["scenarios"]) {
      ScenarioOutcome o;
      o.scenario = s.value("scenario", std::string());
      o.cost = s.value("cost", 0.0);
      if (s.contains("metrics")) o.metrics = MetricsFromJson(s["metrics"]);
      e.scenarios.push_back(std::move(o));
    }
  }
  return e;
}

json ProgressToJson(const TuningProgress& p) {
  return {{"done", p.done},
          {"budget", p.budget},
          {"best_objective", p.best_index >= 0 ? json(p.best_objective) : json(nullptr)},
          {"best_index", p.best_index},
          {"elapsed_seconds", p.elapsed_seconds},
          {"eta_seconds", p.eta_seconds},
          {"stage", p.stage}};
}

json TuningResultToJson(const TuningResult& r, const json& id) {
  json best = nullptr;
  if (r.best) best = {{"objective", r.best->objective}, {"params", ParamsToJson(r.best_params)}};
  json ensembles = json::array();
  for (size_t k = 0; k < r.ensembles.size(); ++k) ensembles.push_back(EnsembleReportToJson(r.ensembles[k], k));
  json pareto = json::array();
  for (const ParetoPoint& p : r.pareto) {
    pareto.push_back({{"index", p.index}, {"params", ParamsToJson(p.params)}, {"objectives", p.objectives}});
  }
  return {{"best", best},
          {"baseline", {{"objective", r.baseline.objective}}},
          {"evaluations", r.evaluations},
          {"seconds", r.seconds},
          {"id", id},
          {"ensembles", ensembles},
          {"pareto", pareto}};
}

}  // namespace vt
