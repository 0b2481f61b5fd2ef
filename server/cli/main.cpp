// vesseltune: the command-line entry point. One table of sub-commands
// (commands.h); main parses each command's options from its table, answers
// -h/--help and --version, and reports every error as one line on stderr (the
// API's JSON error body with --json) with a non-zero exit status.
#include <algorithm>
#include <iostream>
#include <string>

#include "engine/config_error.h"
#include "server/cli/commands.h"
#include "server/cli/common.h"
#include "server/cli/failure.h"
#include "server/codec/json_io.h"

namespace {

void PrintTopUsage(std::ostream& out) {
  out << "usage: vesseltune COMMAND [options]   (vesseltune COMMAND --help for each)\n"
         "       vesseltune --version | --help\n\ncommands:\n";
  for (const auto& c : vt::CommandTable()) {
    std::string left = "  " + c.name;
    left.resize(std::max<size_t>(16, left.size() + 1), ' ');
    out << left << c.summary << "\n";
  }
}

const vt::Command* FindCommand(const std::string& name) {
  for (const auto& c : vt::CommandTable()) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

/// A command of two words ("scenarios sample") wins over the first word alone;
/// `words` says how many argv entries the name took.
const vt::Command* FindCommandAt(int argc, char** argv, int* words) {
  if (argc > 2) {
    if (const vt::Command* c = FindCommand(std::string(argv[1]) + " " + argv[2])) {
      *words = 2;
      return c;
    }
  }
  *words = 1;
  return FindCommand(argv[1]);
}

bool AsksForHelp(int argc, char** argv) {
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") return true;
  }
  return argc > 2 && std::string(argv[2]) == "help";
}

/// vesseltune help [COMMAND] [--json]: the top usage, a command's help, or
/// every command's table as JSON; --help and -h there ask for the same.
int RunHelp(int argc, char** argv, bool as_json) {
  std::string name;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--json" || a == "--help" || a == "-h") continue;  // `help --help` is the help itself
    if (!name.empty()) name += ' ';
    name += argv[i];
  }
  if (!name.empty()) {
    const vt::Command* c = FindCommand(name);
    if (c == nullptr) throw vt::ConfigError("COMMAND", "unknown command '" + name + "' (see vesseltune --help)");
    std::cout << (as_json ? vt::HelpJson(*c).dump(2) : vt::HelpText(*c)) << (as_json ? "\n" : "");
    return 0;
  }
  if (!as_json) {
    PrintTopUsage(std::cout);
    return 0;
  }
  vt::json commands = vt::json::array();
  for (const auto& c : vt::CommandTable()) commands.push_back(vt::HelpJson(c));
  std::cout << vt::json{{"items", commands}}.dump(2) << "\n";
  return 0;
}

int Run(int argc, char** argv, bool as_json) {
  const std::string first = argv[1];
  if (first == "--help" || first == "-h" || first == "help") return RunHelp(argc, argv, as_json);
  int words = 1;
  const vt::Command* c = first == "--version" ? FindCommand("version") : FindCommandAt(argc, argv, &words);
  if (c == nullptr) throw vt::ConfigError("COMMAND", "unknown command '" + first + "' (see vesseltune --help)");
  if (AsksForHelp(argc, argv)) {
    std::cout << (as_json ? vt::HelpJson(*c).dump(2) + "\n" : vt::HelpText(*c));
    return 0;
  }
  const vt::Args args(argc, argv, 1 + words, c->options);
  if (c->needs_action && args.positional().empty()) {
    if (as_json) throw vt::ConfigError("ACTION", "vesseltune " + c->name + " needs an action (see --help)");
    std::cout << vt::HelpText(*c);
    return 2;
  }
  return c->run(args);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    PrintTopUsage(std::cout);
    return 2;
  }
  const bool as_json = vt::WantsJson(argc, argv);
  int words = 1;
  const vt::Command* c = FindCommandAt(argc, argv, &words);
  try {
    return Run(argc, argv, as_json);
  } catch (...) {
    const vt::Failure f = vt::DescribeCurrentException();
    ReportFailure(c ? c->name : "", f, as_json);
    return f.exit_status;
  }
}
