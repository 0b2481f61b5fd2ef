#include "server/codec/tuning_json.h"

#include <cmath>
#include <limits>

#include "engine/config_error.h"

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

ObjectiveSpec ObjectiveFromJson(const json& j, const std::string& field) {
  RequireObject(j, field);
  ObjectiveSpec o;
  for (const auto& [key, value] : j.items()) {
    const std::string f = field + "." + key;
    if (key == "metric") {
      o.metric = StringField(value, f);
    } else if (key == "weights") {
      if (!value.is_array() || value.size() != 3) throw ConfigError(f, "must be an array of 3 numbers (x, y, psi)");
      for (size_t i = 0; i < 3; ++i) o.weights[i] = NumberFromJson(value[i], f + "[" + std::to_string(i) + "]");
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

TuningSpec TuningSpecFromJson(const json& j) {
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
        try {
          spec.scenarios.push_back(ScenarioFromJson(value[i], f));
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
    } else if (key == "constraints") {
      if (!value.is_array()) throw ConfigError(key, "must be an array of strings");
      for (size_t i = 0; i < value.size(); ++i) {
        spec.constraints.push_back(StringField(value[i], "constraints[" + std::to_string(i) + "]"));
      }
    } else if (key == "algorithm") {
      spec.algorithm = ParseAlgorithm(StringField(value, key), key);
    } else if (key == "local_refine") {
      spec.local_refine = BoolField(value, key);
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

ResolvedTuning ResolvedTuningFromJson(const json& j) { return ResolveTuning(TuningSpecFromJson(j)); }

json TuningSpecToJson(const TuningSpec& spec) {
  json scenarios = json::array();
  for (const Scenario& s : spec.scenarios) scenarios.push_back(ScenarioSpecToJson(s));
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
        {"saturation_weight", o.saturation_weight}}},
      {"constraints", spec.constraints},
      {"algorithm", AlgorithmName(spec.algorithm)},
      {"local_refine", spec.local_refine},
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
  return {{"best", best},
          {"baseline", {{"objective", r.baseline.objective}}},
          {"evaluations", r.evaluations},
          {"seconds", r.seconds},
          {"id", id}};
}

}  // namespace vt
