// vesseltune db: online backup and restore of the database file (SQLite's
// backup API, db/backup.h), and the integrity check that says whether a file
// is damaged. A backup is consistent while the server writes.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "db/backup.h"
#include "db/integrity.h"
#include "db/sqlite.h"
#include "engine/config_error.h"
#include "server/cli/args.h"
#include "server/cli/commands.h"

namespace vt {
namespace {

const char* const kSummary =
    "Online backup and restore of the database.\n"
    "  backup --db PATH --out FILE    a consistent copy while the server keeps writing\n"
    "  restore --from FILE --db PATH  checks FILE and copies it into PATH (stop the server first)\n"
    "  check --db PATH                PRAGMA integrity_check: exit 0 when sound, 1 when damaged";

std::string Required(const Args& args, const std::string& name) {
  if (!args.Has(name)) throw ConfigError("--" + name, "is required");
  return args.Get(name);
}

/// A file the action reads: a missing one is the user's typo (exit 2 naming
/// the option), never an empty database made in its place.
std::string ExistingFile(const Args& args, const std::string& name) {
  const std::string path = Required(args, name);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw ConfigError("--" + name, "no database file at '" + path + "'");
  }
  return path;
}

int Check(const Args& args) {
  const std::string path = ExistingFile(args, "db");
  std::vector<std::string> problems;
  {
    db::Connection conn(path, 5000);
    problems = db::CheckIntegrity(conn, true);
  }
  if (args.Has("json")) {
    std::cout << nlohmann::json{{"action", "check"}, {"file", path}, {"ok", problems.empty()}, {"problems", problems}}
                     .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)
              << "\n";
  } else if (problems.empty()) {
    std::fprintf(stderr, "vesseltune db check: %s: ok\n", path.c_str());
  } else {
    std::fprintf(stderr, "vesseltune db check: %s is damaged (%zu problems); restore a backup (docs/deploy.md):\n",
                 path.c_str(), problems.size());
    for (const std::string& p : problems) std::fprintf(stderr, "  %s\n", p.c_str());
  }
  return problems.empty() ? 0 : 1;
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
    Report(args, "backup", out, db::Backup(ExistingFile(args, "db"), out));
    return 0;
  }
  if (action == "restore") {
    const std::string target = Required(args, "db");
    Report(args, "restore", target, db::Restore(ExistingFile(args, "from"), target));
    return 0;
  }
  if (action == "check") return Check(args);
  throw ConfigError("ACTION", "unknown db action '" + action + "' (use backup, restore or check)");
}

}  // namespace

Command DbCommand() {
  return {"db",
          "online backup, restore and integrity check of the database file",
          "db backup|restore|check [options]",
          kSummary,
          {
              {"db", true, false, "the database file", "", "yes"},
              {"out", true, false, "backup: the file to write (replaced when complete)", "", "for backup"},
              {"from", true, false, "restore: the backup to restore", "", "for restore"},
              {"json", false, false,
               "print the result as one JSON object on stdout: {action, file, pages, page_size, seconds}; "
               "check: {action, file, ok, problems}"},
          },
          {"vesseltune db backup --db data/vesseltune.db --out backup.db",
           "vesseltune db restore --from backup.db --db data/vesseltune.db",
           "vesseltune db check --db data/vesseltune.db --json"},
          true,
          Run};
}

}  // namespace vt
