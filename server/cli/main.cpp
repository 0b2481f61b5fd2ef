// vesseltune: the command-line entry point. One table of sub-commands; every
// error becomes one line on stderr and a non-zero exit status.
#include <cstdio>
#include <exception>
#include <iostream>

#include "server/cli/commands.h"
#include "engine/config_error.h"

namespace {

const std::vector<vt::Command>& CommandTable() {
  static const std::vector<vt::Command> table = {
      {"simulate", "run one scenario with one controller", vt::RunSimulate},
      {"scenarios", "list the built-in scenarios", vt::RunScenarios},
      {"controllers", "list the controllers and their parameter schemas", vt::RunControllers},
      {"compare", "run several controllers on one scenario, side by side", vt::RunCompare},
      {"reproduce", "the paper's study: Tables 3 and 4 beside ours, Figs. 4-13 as CSV", vt::RunReproduce},
      {"runs", "list, show, export or delete stored runs", vt::RunRuns},
      {"tune", "auto-tune a controller's parameters with NLopt (nightly jobs)", vt::RunTune},
      {"serve", "serve the HTTP/JSON API and the dashboard", vt::RunServe},
      {"health", "probe a server's /api/health (exit 0 when ok)", vt::RunHealth},
      {"nightly", "submit a tuning job to a server every day at a time of day", vt::RunNightly},
      {"db", "online backup and restore of the database file", vt::RunDb},
  };
  return table;
}

void PrintTopUsage() {
  std::cout << "usage: vesseltune COMMAND [options]   (vesseltune COMMAND --help for each)\n\ncommands:\n";
  for (const auto& c : CommandTable()) {
    std::string left = "  " + c.name;
    left.resize(16, ' ');
    std::cout << left << c.summary << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "help") {
    PrintTopUsage();
    return argc < 2 ? 2 : 0;
  }
  const std::string name = argv[1];
  for (const auto& c : CommandTable()) {
    if (c.name != name) continue;
    try {
      return c.run(argc, argv);
    } catch (const vt::ConfigError& e) {
      std::cerr << "vesseltune " << name << ": error: " << e.field() << ": " << e.message() << "\n";
      return 2;
    } catch (const std::exception& e) {
      std::cerr << "vesseltune " << name << ": error: " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << "vesseltune: error: unknown command '" << name << "' (see vesseltune --help)\n";
  return 2;
}
