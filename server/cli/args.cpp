#include "server/cli/args.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "engine/config_error.h"

namespace vt {

double ParseNumber(const std::string& text, const std::string& field) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  auto res = std::from_chars(text.data(), end, v);
  if (res.ec != std::errc() || res.ptr != end) throw ConfigError(field, "not a number: '" + text + "'");
  if (!std::isfinite(v)) throw ConfigError(field, "must be a finite number, got " + text);
  return v;
}

Args::Args(int argc, char** argv, int first, const std::vector<OptionSpec>& specs) {
  for (const OptionSpec& s : specs) declared_.insert(s.name);
  for (int i = first; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "-h") {
      values_["help"].push_back("");
      continue;
    }
    if (arg.rfind("--", 0) != 0) {
      positional_.push_back(arg);
      continue;
    }
    std::string name = arg.substr(2), value;
    bool inline_value = false;
    if (auto eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      inline_value = true;
    }
    if (name == "help") {
      values_["help"].push_back("");
      continue;
    }
    const OptionSpec* spec = nullptr;
    for (const OptionSpec& s : specs) {
      if (s.name == name) spec = &s;
    }
    if (spec == nullptr) throw ConfigError("--" + name, "unknown option (see --help)");
    if (spec->takes_value && !inline_value) {
      if (i + 1 >= argc) throw ConfigError("--" + name, "needs a value");
      value = argv[++i];
    }
    if (!spec->takes_value && inline_value) throw ConfigError("--" + name, "takes no value");
    if (!spec->repeatable && values_.count(name)) throw ConfigError("--" + name, "given more than once");
    values_[name].push_back(value);
  }
}

void Args::RequireDeclared(const std::string& name) const {
  if (!Declares(name)) throw std::logic_error("option --" + name + " is read but not in the command's table");
}

bool Args::Has(const std::string& name) const {
  RequireDeclared(name);
  return values_.count(name) > 0;
}

std::string Args::Get(const std::string& name, const std::string& fallback) const {
  RequireDeclared(name);
  auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second.back();
}

std::vector<std::string> Args::GetAll(const std::string& name) const {
  RequireDeclared(name);
  auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

double Args::GetNumber(const std::string& name, double fallback) const {
  return Has(name) ? ParseNumber(Get(name), "--" + name) : fallback;
}

long Args::GetInteger(const std::string& name, long fallback) const {
  if (!Has(name)) return fallback;
  const double v = ParseNumber(Get(name), "--" + name);
  if (v != std::floor(v) || std::abs(v) > 9e15) throw ConfigError("--" + name, "must be an integer, got " + Get(name));
  return static_cast<long>(v);
}

namespace {

std::string RequiredMarker(const OptionSpec& s) {
  if (s.required.empty()) return "";
  return s.required == "yes" ? "(required) " : "(required " + s.required + ") ";
}

}  // namespace

std::string HelpText(const Command& c) {
  std::string out = "usage: vesseltune " + c.usage + "\n" + c.description + "\n\noptions:\n";
  for (const OptionSpec& s : c.options) {
    std::string left = "  --" + s.name + (s.takes_value ? " VALUE" : "");
    if (left.size() < 28) left.resize(28, ' ');
    out += left + " " + RequiredMarker(s) + s.help;
    if (!s.default_value.empty()) out += " (default: " + s.default_value + ")";
    if (s.repeatable) out += " (repeatable)";
    out += "\n";
  }
  out += "  -h, --help                 this text\n";
  out += c.examples.size() == 1 ? "\nexample:\n" : "\nexamples:\n";
  for (const std::string& e : c.examples) out += "  " + e + "\n";
  return out;
}

nlohmann::json HelpJson(const Command& c) {
  nlohmann::json options = nlohmann::json::array();
  for (const OptionSpec& s : c.options) {
    options.push_back({{"name", s.name},
                       {"takes_value", s.takes_value},
                       {"repeatable", s.repeatable},
                       {"help", s.help},
                       {"default", s.default_value.empty() ? nlohmann::json() : nlohmann::json(s.default_value)},
                       {"required", s.required.empty() ? nlohmann::json() : nlohmann::json(s.required)}});
  }
  return {{"name", c.name},          {"summary", c.summary}, {"usage", c.usage}, {"description", c.description},
          {"options", options},      {"examples", c.examples}};
}

}  // namespace vt
