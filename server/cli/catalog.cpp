// vesseltune controllers: what can be run, as text or --json ({"items":
// [...]}, the body of GET /api/controllers). Scenarios: scenarios.cpp.
#include <cstdio>
#include <iostream>

#include "engine/controller_registry.h"
#include "engine/scenario.h"
#include "server/cli/commands.h"
#include "server/cli/common.h"
#include "server/codec/json_io.h"

namespace vt {
namespace {

int RunControllers(const Args& args) {
  if (args.Has("json")) {
    json items = json::array();
    for (const ControllerInfo& c : Controllers()) items.push_back(ControllerInfoToJson(c));
    std::cout << ItemList(items).dump(2) << "\n";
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

}  // namespace

Command ControllersCommand() {
  return {"controllers",
          "list the controllers and their parameter schemas",
          "controllers [--json]",
          "Lists the controllers with their parameter schemas.",
          {{"json", false, false, "print the schemas as JSON: {\"items\": [...]}, as GET /api/controllers"}},
          {"vesseltune controllers --json"},
          false,
          RunControllers};
}

}  // namespace vt
