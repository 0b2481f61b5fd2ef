#pragma once
/// A small command-line parser for the sub-commands: `--name value`,
/// `--name=value`, flags, repeatable options, and `--help` text generated from
/// the same table. Errors are ConfigError naming the option ("--h").
#include <map>
#include <string>
#include <vector>

namespace vt {

struct OptionSpec {
  std::string name;  ///< without the leading dashes
  bool takes_value{true};
  bool repeatable{false};
  std::string help;
};

class Args {
 public:
  /// Parses argv[first..argc). Throws ConfigError for unknown options or missing values.
  Args(int argc, char** argv, int first, const std::vector<OptionSpec>& specs);

  bool Has(const std::string& name) const { return values_.count(name) > 0; }
  std::string Get(const std::string& name, const std::string& fallback = "") const;
  std::vector<std::string> GetAll(const std::string& name) const;
  /// A finite number, or ConfigError("--name").
  double GetNumber(const std::string& name, double fallback) const;
  long GetInteger(const std::string& name, long fallback) const;
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positional_;
};

/// "usage: vesseltune NAME [options]" plus one line per option.
std::string Usage(const std::string& command, const std::string& summary, const std::vector<OptionSpec>& specs);

/// Strict number parsing of a whole string; ConfigError(field) otherwise.
double ParseNumber(const std::string& text, const std::string& field);

}  // namespace vt
