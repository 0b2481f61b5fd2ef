// vesseltune version (also vesseltune --version): the version of this build,
// the one GET /api/health reports and every stored run is stamped with.
#include <iostream>

#include "db/database.h"
#include "server/cli/commands.h"
#include "server/codec/json_io.h"
#include "server/store/run_storage.h"

namespace vt {
namespace {

int Run(const Args& args) {
  if (args.Has("json")) {
    std::cout << json{{"version", EngineVersion()}, {"schema_version", db::kSchemaVersion}}.dump() << "\n";
  } else {
    std::cout << "vesseltune " << EngineVersion() << "\n";
  }
  return 0;
}

}  // namespace

Command VersionCommand() {
  return {"version",
          "print the version (also vesseltune --version)",
          "version [--json]",
          "Prints the version of this build, as GET /api/health reports it; with --json\n"
          "{\"version\": ..., \"schema_version\": ...} (the database schema this build writes).",
          {{"json", false, false, "print one JSON object"}},
          {"vesseltune --version", "vesseltune version --json"},
          false,
          Run};
}

}  // namespace vt
