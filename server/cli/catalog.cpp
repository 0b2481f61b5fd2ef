// vesseltune scenarios / controllers: what can be run, as text or --json.
#include <cstdio>
#include <iostream>

#include "server/cli/commands.h"
#include "server/cli/args.h"
#include "engine/controller_registry.h"
#include "engine/scenario.h"
#include "server/codec/json_io.h"

namespace vt {

int RunScenarios(int argc, char** argv) {
  const std::vector<OptionSpec> specs = {{"json", false, false, "print the full scenarios as JSON"}};
  const Args args(argc, argv, 2, specs);
  if (args.Has("help")) {
    std::cout << Usage("scenarios", "Lists the built-in scenarios.", specs);
    return 0;
  }
  if (args.Has("json")) {
    json out = json::array();
    for (const std::string& name : ScenarioNames()) out.push_back(ScenarioToJson(FindScenario(name)));
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  for (const std::string& name : ScenarioNames()) {
    const Scenario s = FindScenario(name);
    std::printf("%-14s T=%g s h=%g s  %s\n", name.c_str(), s.T, s.h, s.description.c_str());
  }
  return 0;
}

int RunControllers(int argc, char** argv) {
  const std::vector<OptionSpec> specs = {{"json", false, false, "print the schemas as JSON"}};
  const Args args(argc, argv, 2, specs);
  if (args.Has("help")) {
    std::cout << Usage("controllers", "Lists the controllers with their parameter schemas.", specs);
    return 0;
  }
  if (args.Has("json")) {
    json out = json::array();
    for (const ControllerInfo& c : Controllers()) out.push_back(ControllerInfoToJson(c));
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  for (const ControllerInfo& c : Controllers()) {
    std::printf("%s: %s\n", c.name.c_str(), c.summary.c_str());
    for (const ParamSpec& p : c.schema) {
      std::printf("  %-12s %12g  [%g, %g] %-10s %s%s\n", p.name.c_str(), p.default_value, p.min, p.max,
                  p.unit.c_str(), p.doc.c_str(), p.tunable ? " (tunable)" : "");
    }
  }
  return 0;
}

}  // namespace vt
