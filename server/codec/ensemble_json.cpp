#include "server/codec/ensemble_json.h"

#include <cmath>
#include <limits>

#include "engine/config_error.h"

namespace vt {
namespace {

void RequireObject(const json& j, const std::string& field) {
  if (!j.is_object()) throw ConfigError(field, std::string("must be an object, got ") + j.type_name());
}

/// Seeds are 64-bit: read them as integers, never through a double.
std::uint64_t SeedFromJson(const json& j, const std::string& field) {
  if (j.is_number_unsigned()) return j.get<std::uint64_t>();
  if (j.is_number_integer() && j.get<std::int64_t>() >= 0) return static_cast<std::uint64_t>(j.get<std::int64_t>());
  throw ConfigError(field, "must be a non-negative integer, got " + j.dump());
}

const std::pair<const char*, DistributionKind> kDistributions[] = {
    {"rel_uniform", DistributionKind::kRelUniform}, {"rel_normal", DistributionKind::kRelNormal},
    {"add_uniform", DistributionKind::kAddUniform}, {"normal", DistributionKind::kNormal},
    {"uniform", DistributionKind::kUniform}};

const char* DistributionName(DistributionKind k) {
  for (const auto& [name, kind] : kDistributions) {
    if (kind == k) return name;
  }
  return "?";
}

Distribution DistributionFromJson(const json& j, const std::string& field) {
  RequireObject(j, field);
  if (j.size() != 1) {
    throw ConfigError(field, "must have exactly one of rel_uniform, rel_normal, add_uniform, normal, uniform");
  }
  // Not `*j.items().begin()`: that proxy is a temporary, and its key would dangle.
  const std::string key = j.begin().key();
  const json& value = j.begin().value();
  const std::string f = field + "." + key;
  for (const auto& [name, kind] : kDistributions) {
    if (key != name) continue;
    Distribution d;
    d.kind = kind;
    if (kind == DistributionKind::kUniform) {
      if (!value.is_array() || value.size() != 2) throw ConfigError(f, "must be [lo, hi]");
      d.a = NumberFromJson(value[0], f + "[0]");
      d.b = NumberFromJson(value[1], f + "[1]");
      RequireFiniteInRange(f + "[0]", d.a, -1e6, 1e6);
      RequireFiniteInRange(f + "[1]", d.b, d.a, 1e6);
    } else {
      d.a = NumberFromJson(value, f);
      // A relative spread above 1 could flip a coefficient's sign.
      const bool relative = kind == DistributionKind::kRelUniform || kind == DistributionKind::kRelNormal;
      RequireFiniteInRange(f, d.a, 0.0, relative ? 1.0 : 1e6);
    }
    return d;
  }
  throw ConfigError(f, "unknown distribution (known: rel_uniform, rel_normal, add_uniform, normal, uniform [lo, hi])");
}

EnsembleAggregate AggregateFromJson(const json& j, const std::string& field) {
  if (!j.is_string()) throw ConfigError(field, std::string("must be a string, got ") + j.type_name());
  const std::string s = j.get<std::string>();
  for (EnsembleAggregate a : {EnsembleAggregate::kMean, EnsembleAggregate::kMax, EnsembleAggregate::kCvar,
                              EnsembleAggregate::kQuantile}) {
    if (s == EnsembleAggregateName(a)) return a;
  }
  throw ConfigError(field, "must be \"mean\", \"max\", \"cvar\" or \"quantile\", got \"" + s + "\"");
}

json SpreadToJson(const Spread& s) {
  return {{"min", s.min}, {"median", s.median}, {"p90", s.p90}, {"max", s.max}};
}

json DistributionToJson(const EnsembleDistribution& d) {
  static const char* const kAxes[] = {"x", "y", "psi"};
  json axes = json::array();
  for (size_t i = 0; i < 3; ++i) {
    json a = SpreadToJson(d.axes[i]);
    a["axis"] = kAxes[i];
    axes.push_back(a);
  }
  return {{"axes", axes},
          {"cost", SpreadToJson(d.cost)},
          {"worst_index", d.worst_index},
          {"aggregate", d.aggregate},
          {"diverged", d.diverged}};
}

}  // namespace

const char* EnsembleAggregateName(EnsembleAggregate a) {
  switch (a) {
    case EnsembleAggregate::kMean: return "mean";
    case EnsembleAggregate::kMax: return "max";
    case EnsembleAggregate::kCvar: return "cvar";
    case EnsembleAggregate::kQuantile: return "quantile";
  }
  return "?";
}

ScenarioEnsemble EnsembleFromJson(const json& j, const ScenarioCatalog& catalog, const std::string& field) {
  RequireObject(j, field);
  if (!j.contains("base")) throw ConfigError(field + ".base", "is required (a scenario name or object)");
  ScenarioEnsemble e;
  for (const auto& [key, value] : j.items()) {
    const std::string f = field + "." + key;
    if (key == "base") {
      try {
        e.base = ScenarioFromJson(value, catalog, f);
      } catch (const ConfigError& err) {
        throw ConfigError(err.field() == "scenario" ? f : err.field(), err.message());
      }
    } else if (key == "samples") {
      const double n = NumberFromJson(value, f);
      if (n != std::floor(n) || n < 1 || n > kMaxEnsembleSamples) {
        throw ConfigError(f, "must be an integer in [1, " + std::to_string(kMaxEnsembleSamples) + "], got " +
                                 value.dump());
      }
      e.samples = static_cast<int>(n);
    } else if (key == "seed") {
      e.seed = SeedFromJson(value, f);
    } else if (key == "held_out_seed") {
      e.held_out_seed = value.is_null() ? 0 : SeedFromJson(value, f);
    } else if (key == "vary") {
      RequireObject(value, f);
      for (const auto& [quantity, dist] : value.items()) {
        e.vary[quantity] = DistributionFromJson(dist, f + "." + quantity);
      }
    } else if (key == "aggregate") {
      e.aggregate = AggregateFromJson(value, f);
    } else if (key == "alpha") {
      e.alpha = NumberFromJson(value, f);
    } else if (key == "q") {
      e.q = NumberFromJson(value, f);
    } else {
      throw ConfigError(f, "unknown field (known: base, samples, seed, vary, aggregate, alpha, q, held_out_seed)");
    }
  }
  if (HeldOut(e).seed == e.seed) {
    throw ConfigError(field + ".held_out_seed", "must differ from seed (the held-out samples would be the same)");
  }
  try {
    ValidateEnsemble(e);
  } catch (const ConfigError& err) {
    throw ConfigError(field + "." + err.field(), err.message());
  }
  return e;
}

ScenarioEnsemble EnsembleFileFromJson(const json& j, const ScenarioCatalog& catalog, const std::string& field) {
  if (j.is_object() && j.size() == 1 && j.contains("ensemble")) return EnsembleFromJson(j["ensemble"], catalog, "ensemble");
  return EnsembleFromJson(j, catalog, field);
}

json EnsembleToJson(const ScenarioEnsemble& e) {
  json base = ScenarioToJson(e.base);
  try {
    if (ScenarioToJson(FindScenario(e.base.name)) == base) base = e.base.name;
  } catch (const ConfigError&) {
    // Not a built-in left unchanged: the whole object.
  }
  json vary = json::object();
  for (const auto& [key, d] : e.vary) {
    vary[key] = {{DistributionName(d.kind), d.kind == DistributionKind::kUniform ? json::array({d.a, d.b}) : json(d.a)}};
  }
  return {{"base", base},
          {"samples", e.samples},
          {"seed", e.seed},
          {"vary", vary},
          {"aggregate", EnsembleAggregateName(e.aggregate)},
          {"alpha", e.alpha},
          {"q", e.q},
          {"held_out_seed", HeldOut(e).seed}};
}

json EnsembleReportToJson(const EnsembleReport& r, size_t index) {
  json held_out = nullptr;
  if (r.has_held_out) {
    held_out = {{"best", DistributionToJson(r.held_out_best)}, {"baseline", DistributionToJson(r.held_out_baseline)}};
  }
  return {{"index", index},
          {"base", r.base},
          {"samples", r.samples},
          {"seed", r.seed},
          {"held_out_seed", r.held_out_seed},
          {"metric", r.metric},
          {"best", DistributionToJson(r.best)},
          {"baseline", DistributionToJson(r.baseline)},
          {"held_out", held_out}};
}

}  // namespace vt
