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

int Run(const Args& args) {
  const std::string action = args.positional().front();
  if (args.positional().size() > 1) throw ConfigError("ACTION", "db " + action + " takes no further argument");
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

}  // namespace

Command DbCommand() {
  return {"db",
          "online backup and restore of the database file",
          "db backup|restore [options]",
          kSummary,
          {
              {"db", true, false, "the database file", "", "yes"},
              {"out", true, false, "backup: the file to write (replaced when complete)", "", "for backup"},
              {"from", true, false, "restore: the backup to restore", "", "for restore"},
          },
          {"vesseltune db backup --db data/vesseltune.db --out backup.db",
           "vesseltune db restore --from backup.db --db data/vesseltune.db"},
          true,
          Run};
}

}  // namespace vt
