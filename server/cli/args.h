#pragma once
/// The command-line conventions of every sub-command, in one place: the
/// option table a command declares (name, value, default, required marker,
/// help), the parser of `--name value`, `--name=value`, flags and repeatable
/// options, and the `--help` text generated from the same table, so that a
/// flag cannot exist without its help. Errors are ConfigError naming the
/// option ("--h").
#include <functional>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace vt {

struct OptionSpec {
  OptionSpec(std::string name_, bool takes_value_, bool repeatable_, std::string help_, std::string default_value_ = "",
             std::string required_ = "")
      : name(std::move(name_)),
        takes_value(takes_value_),
        repeatable(repeatable_),
        help(std::move(help_)),
        default_value(std::move(default_value_)),
        required(std::move(required_)) {}

  std::string name;  ///< without the leading dashes
  bool takes_value;
  bool repeatable;
  std::string help;
  std::string default_value;  ///< what applies without the option, as --help shows it ("" none)
  /// "" optional; "yes" always required; else the condition ("without --spec").
  std::string required;
};

class Args {
 public:
  /// Parses argv[first..argc). Throws ConfigError for unknown options or missing values.
  /// `-h` and `--help` are always accepted (Has("help")).
  Args(int argc, char** argv, int first, const std::vector<OptionSpec>& specs);

  /// Reading an option the table does not declare is a bug (it could never be
  /// given), so Has/Get/GetAll throw std::logic_error for one; Declares tells.
  bool Declares(const std::string& name) const { return name == "help" || declared_.count(name) > 0; }
  bool Has(const std::string& name) const;
  std::string Get(const std::string& name, const std::string& fallback = "") const;
  std::vector<std::string> GetAll(const std::string& name) const;
  /// A finite number, or ConfigError("--name").
  double GetNumber(const std::string& name, double fallback) const;
  long GetInteger(const std::string& name, long fallback) const;
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  void RequireDeclared(const std::string& name) const;

  std::set<std::string> declared_;
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positional_;
};

/// One sub-command: its table, its help and what runs it.
struct Command {
  std::string name;
  std::string summary;      ///< one line for `vesseltune --help`
  std::string usage;        ///< after "vesseltune ", e.g. "runs list|show ID [options]"
  std::string description;  ///< the paragraph --help prints under the usage line
  std::vector<OptionSpec> options;
  std::vector<std::string> examples;  ///< whole command lines, at least one
  /// The first positional argument names an action (runs list, db backup):
  /// without one the command prints its help and exits 2.
  bool needs_action{false};
  std::function<int(const Args&)> run;
};

/// The --help text: usage, description, one line per option with its
/// required marker and default, then the examples.
std::string HelpText(const Command& command);
/// The same as JSON (vesseltune help --json): name, summary, usage,
/// description, options [{name, takes_value, repeatable, help, default,
/// required}], examples.
nlohmann::json HelpJson(const Command& command);

/// Strict number parsing of a whole string; ConfigError(field) otherwise.
double ParseNumber(const std::string& text, const std::string& field);

}  // namespace vt
