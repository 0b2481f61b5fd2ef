#pragma once
/// The `vesseltune` sub-commands, each declared by its table (server/cli/args.h)
/// in its own file. main parses the options, answers -h/--help from the
/// table and reports what the command throws (ConfigError, ApiError, JobError
/// or std::exception) as one line, or as the API's error body with --json.
#include <vector>

#include "server/cli/args.h"

namespace vt {

Command SimulateCommand();
Command ScenariosCommand();
Command ScenarioSampleCommand();
Command ControllersCommand();
Command CompareCommand();
Command ReproduceCommand();
Command RunsCommand();
Command TuneCommand();
Command TuningsCommand();
Command ServeCommand();
Command HealthCommand();
Command NightlyCommand();
Command DbCommand();
Command VersionCommand();

/// Every sub-command, in the order `vesseltune --help` lists them.
const std::vector<Command>& CommandTable();

}  // namespace vt
