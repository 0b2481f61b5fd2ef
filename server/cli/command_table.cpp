#include "server/cli/commands.h"

namespace vt {

const std::vector<Command>& CommandTable() {
  static const std::vector<Command> table = {
      SimulateCommand(), ScenariosCommand(), ControllersCommand(), CompareCommand(), ReproduceCommand(),
      RunsCommand(),     TuneCommand(),      TuningsCommand(),    ServeCommand(),   HealthCommand(),
      NightlyCommand(),  DbCommand(),        VersionCommand(),
      ScenarioSampleCommand(),
  };
  return table;
}

}  // namespace vt
