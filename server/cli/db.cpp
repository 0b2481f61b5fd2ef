// vesseltune db: online backup and restore of the database file (SQLite's
// backup API, db/backup.h). A backup is consistent while the server writes.
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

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

void Report(const Args& args, const char* what, const std::string& file, const db::BackupResult& r) {
  if (args.Has("json")) {
    std::cout << nlohmann::json{{"action", what}, {"file", file}, {"pages", r.pages}, {"page_size", r.page_size},
                                {"seconds", r.seconds}}
                     .dump()
              << "\n";
    return;
  }
  std::fprintf(stderr, "vesseltune db %s: %s: %lld pages of %lld bytes in %.2f s\n", what, file.c_str(),
               static_cast<long long>(r.pages), static_cast<long long>(r.page_size), r.seconds);
}

int Run(const Args& args) {
  const std::string action = args.positional().front();
  if (args.positional().size() > 1) throw ConfigError("ACTION", "db " + action + " takes no further argument");
  if (action == "backup") {
    const std::string out = Required(args, "out");
    Report(args, "backup", out, db::Backup(Required(args, "db"), out));
    return 0;
  }
  if (action == "restore") {
    const std::string target = Required(args, "db");
    Report(args, "restore", target, db::Restore(Required(args, "from"), target));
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
              {"json", false, false, "print the result as one JSON object on stdout {action, file, pages, page_size, seconds}"},
          },
          {"vesseltune db backup --db data/vesseltune.db --out backup.db",
           "vesseltune db restore --from backup.db --db data/vesseltune.db"},
          true,
          Run};
}

}  // namespace vt
