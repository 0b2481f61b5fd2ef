#include "param_schema.h"

#include <stdexcept>

#include "config_error.h"

namespace vt {

const ParamSpec* FindParam(const ParamSchema& schema, const std::string& name) {
  for (const ParamSpec& p : schema) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

ParamValues ParamValues::Resolve(const ParamSchema& schema, const std::map<std::string, double>& overrides) {
  ParamValues out;
  for (const ParamSpec& p : schema) out.values_[p.name] = p.default_value;
  for (const auto& [name, value] : overrides) {
    const ParamSpec* spec = FindParam(schema, name);
    if (spec == nullptr) throw ConfigError("params." + name, "unknown parameter");
    RequireFiniteInRange("params." + name, value, spec->min, spec->max);
    out.values_[name] = value;
  }
  return out;
}

double ParamValues::Get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw std::logic_error("parameter not in schema: " + name);
  return it->second;
}

std::string AxisParamName(const std::string& stem, int axis) { return stem + std::to_string(axis + 1); }

}  // namespace vt
