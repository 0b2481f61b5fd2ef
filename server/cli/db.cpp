// vesseltune db: online backup and restore of the database file (SQLite's
// backup API, db/backup.h). A backup is consistent while the server writes.
#include <cstdio>
#include <iostream>

#include "db/backup.h"
#include "engine/config_error.h"
#include "server/cli/args.h"
#include "server/cli/commands.h"

namespace vt {
namespace {

const char* const kSummary =
    "Online backup and restore of the database.\n"
    "  backup --db PATH --out FILE    a consistent copy while the server keeps writing\n"
    "  restore --from FILE --db PATH  checks FILE and copies it into PATH (stop the server first)";

std::string Required(const Args& args, const std::string& name) {
  if (!args.Has(name)) throw ConfigError("--" + name, "is required");
  return args.Get(name);
}

void Report(const char* what, const std::string& file, const db::BackupResult& r) {
  std::fprintf(stderr, "vesseltune db %s: %s: %lld pages of %lld bytes in %.2f s\n", what, file.c_str(),
               static_cast<long long>(r.pages), static_cast<long long>(r.page_size), r.seconds);
}

}  // namespace

int RunDb(int argc, char** argv) {
  const std::vector<OptionSpec> specs = {
      {"db", true, false, "the database file"},
      {"out", true, false, "backup: the file to write (replaced when complete)"},
      {"from", true, false, "restore: the backup to restore"},
  };
  const std::string action = argc > 2 ? argv[2] : "";
  if (action.empty() || action == "--help" || action == "help") {
    std::cout << Usage("db ACTION", kSummary, specs);
    return action.empty() ? 2 : 0;
  }
  const Args args(argc, argv, 3, specs);
  if (args.Has("help")) {
    std::cout << Usage("db " + action, kSummary, specs);
    return 0;
  }
  if (action == "backup") {
    const std::string out = Required(args, "out");
    Report("backup", out, db::Backup(Required(args, "db"), out));
    return 0;
  }
  if (action == "restore") {
    const std::string target = Required(args, "db");
    Report("restore", target, db::Restore(Required(args, "from"), target));
    return 0;
  }
  throw ConfigError("ACTION", "unknown db action '" + action + "' (use backup or restore)");
}

}  // namespace vt
