#include "server/cli/commands.h"

namespace vt {

const std::vector<Command>& CommandTable() {
  static const std::vector<Command> table = {
      SimulateCommand(), ScenariosCommand(), ScenarioSampleCommand(), ControllersCommand(), CompareCommand(),
      ReproduceCommand(),
      RunsCommand(),     TuneCommand(),      TuningsCommand(),    ServeCommand(),   HealthCommand(),
      NightlyCommand(),  DbCommand(),        VersionCommand(),
  };
  return table;
}

}  // namespace vt
