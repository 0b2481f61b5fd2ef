#pragma once
/// The `vesseltune` sub-commands. Each returns the process exit status; errors
/// are thrown (ConfigError or std::exception) and reported by main as one line.
#include <functional>
#include <string>
#include <vector>

namespace vt {

struct Command {
  std::string name;
  std::string summary;
  /// argv[0] is the program, argv[1] the sub-command; options start at argv[2].
  std::function<int(int argc, char** argv)> run;
};

int RunSimulate(int argc, char** argv);
int RunScenarios(int argc, char** argv);
int RunControllers(int argc, char** argv);
int RunCompare(int argc, char** argv);
int RunReproduce(int argc, char** argv);
int RunRuns(int argc, char** argv);
int RunTune(int argc, char** argv);
int RunServe(int argc, char** argv);
int RunHealth(int argc, char** argv);
int RunNightly(int argc, char** argv);
int RunDb(int argc, char** argv);

}  // namespace vt
