#include "server/cli/args.h"

#include <charconv>
#include <cmath>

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
  for (int i = first; i < argc; ++i) {
    std::string arg = argv[i];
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
    const OptionSpec* spec = nullptr;
    for (const OptionSpec& s : specs) {
      if (s.name == name) spec = &s;
    }
    if (name == "help") {
      values_["help"].push_back("");
      continue;
    }
    if (spec == nullptr) throw ConfigError("--" + name, "unknown option (see --help)");
    if (spec->takes_value && !inline_value) {
      if (i + 1 >= argc) throw ConfigError("--" + name, "needs a value");
      value = argv[++i];
    }
    if (!spec->repeatable && values_.count(name)) throw ConfigError("--" + name, "given more than once");
    values_[name].push_back(value);
  }
}

std::string Args::Get(const std::string& name, const std::string& fallback) const {
  auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second.back();
}

std::vector<std::string> Args::GetAll(const std::string& name) const {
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

std::string Usage(const std::string& command, const std::string& summary, const std::vector<OptionSpec>& specs) {
  std::string out = "usage: vesseltune " + command + " [options]\n" + summary + "\n\noptions:\n";
  for (const OptionSpec& s : specs) {
    std::string left = "  --" + s.name + (s.takes_value ? " VALUE" : "");
    if (left.size() < 28) left.resize(28, ' ');
    out += left + " " + s.help + (s.repeatable ? " (repeatable)" : "") + "\n";
  }
  out += "  --help                     this text\n";
  return out;
}

}  // namespace vt
