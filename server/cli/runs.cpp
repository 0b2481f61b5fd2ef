// vesseltune runs list|show|export|delete: the stored runs from a script.
// The database is --db PATH, else $VESSELTUNE_DB, else ./data/vesseltune.db.
#include <cstdio>
#include <fstream>
#include <iostream>

#include "server/cli/commands.h"
#include "server/cli/common.h"
#include "server/codec/error_json.h"
#include "engine/config_error.h"
#include "server/store/run_storage.h"

namespace vt {
namespace {

constexpr const char* kSummary =
    "Lists, shows, exports (CSV) and deletes stored runs.\n"
    "  vesseltune runs list [filters] [--sort KEY] [--limit N] [--cursor C] [--json]\n"
    "  vesseltune runs show ID [--json]\n"
    "  vesseltune runs export ID [--out FILE]   (CSV of the whole series; stdout by default)\n"
    "  vesseltune runs delete ID [--json]";

std::vector<OptionSpec> RunsOptions() {
  return {
      DatabaseOption("SQLite database holding the runs (must exist)"),
      {"json", false, false, "print JSON (list: {\"items\": [...], \"runs\": [...], \"next_cursor\"}, as GET /api/runs)"},
      {"scenario", true, false, "list: only runs of this scenario"},
      {"controller", true, false, "list: only runs of this controller"},
      {"tag", true, false, "list: only runs with this tag"},
      {"label", true, false, "list: only runs with this label"},
      {"status", true, false, "list: only runs with this status (done, diverged)"},
      {"created-after", true, false, "list: created at or after (ISO 8601 UTC or Unix ms)"},
      {"created-before", true, false, "list: created before (ISO 8601 UTC or Unix ms)"},
      {"sort", true, false, "list: created, itae_sum, itae_x, itae_y, itae_psi or id; '-' descending", "-created"},
      {"limit", true, false, "list: runs per page, 1..1000", "50"},
      {"cursor", true, false, "list: the next_cursor of the previous page"},
      {"out", true, false, "export: write the CSV to this file", "stdout"},
  };
}

// The option a storage field error came from ("created_after" -> "--created-after").
[[noreturn]] void RethrowAsOption(const db::FieldError& e) {
  std::string option = e.field();
  for (char& ch : option) {
    if (ch == '_') ch = '-';
  }
  throw ConfigError("--" + option, e.message());
}

int64_t RunIdArgument(const Args& args, const std::string& action) {
  return IdArgument(args, "runs " + action + " needs one run id");
}

[[noreturn]] void NotFound(int64_t id) { throw ApiError(ErrorCode::kNotFound, "no run " + std::to_string(id)); }

int List(db::Database& database, const Args& args) {
  if (args.positional().size() > 1) throw ConfigError("ID", "runs list takes no id");
  std::map<std::string, std::string> params;
  for (const char* key : {"scenario", "controller", "tag", "label", "status", "sort", "limit", "cursor"}) {
    if (args.Has(key)) params[key] = args.Get(key);
  }
  if (args.Has("created-after")) params["created_after"] = args.Get("created-after");
  if (args.Has("created-before")) params["created_before"] = args.Get("created-before");
  db::Page<db::RunRow> page;
  try {
    page = database.ListRuns(db::RunQuery::FromParams(params));
  } catch (const db::FieldError& e) {
    RethrowAsOption(e);
  }
  if (args.Has("json")) {
    json runs = json::array();
    for (const db::RunRow& r : page.items) runs.push_back(RunToJson(r));
    json out = ItemList(runs, "runs");
    out["next_cursor"] = page.next_cursor.empty() ? json(nullptr) : json(page.next_cursor);
    std::cout << out.dump() << "\n";
    return 0;
  }
  std::printf("%6s  %-24s  %-14s  %-12s  %12s %12s %12s %12s  %s\n", "id", "created", "scenario", "controller",
              "itae_x", "itae_y", "itae_psi", "itae_sum", "label / tags");
  for (const db::RunRow& r : page.items) {
    std::string tags;
    for (const std::string& t : r.tags) tags += (tags.empty() ? "" : ",") + t;
    std::printf("%6lld  %-24s  %-14s  %-12s  %12.6g %12.6g %12.6g %12.6g  %s%s%s\n", static_cast<long long>(r.id),
                db::FormatTimeMs(r.created_at_ms).c_str(), r.scenario.c_str(), r.controller.c_str(), r.itae[0],
                r.itae[1], r.itae[2], r.itae_sum, r.label.c_str(), tags.empty() ? "" : " [", tags.empty() ? "" : (tags + "]").c_str());
  }
  if (!page.next_cursor.empty()) std::printf("more: --cursor '%s'\n", page.next_cursor.c_str());
  return 0;
}

int Show(db::Database& database, const Args& args) {
  const int64_t id = RunIdArgument(args, "show");
  const auto run = database.GetRun(id);
  if (!run) NotFound(id);
  const json j = RunToJson(*run, true);
  std::cout << (args.Has("json") ? j.dump() : j.dump(2)) << "\n";
  return 0;
}

int Export(db::Database& database, const Args& args) {
  const int64_t id = RunIdArgument(args, "export");
  if (!database.GetRun(id)) NotFound(id);
  if (args.Has("out")) {
    std::ofstream out(args.Get("out"));
    if (!out) throw ConfigError("--out", "cannot write '" + args.Get("out") + "'");
    if (!ExportRunCsv(database, id, out)) NotFound(id);
    return 0;
  }
  if (!ExportRunCsv(database, id, std::cout)) NotFound(id);
  return 0;
}

int Delete(db::Database& database, const Args& args) {
  const int64_t id = RunIdArgument(args, "delete");
  if (!database.DeleteRun(id)) NotFound(id);
  if (args.Has("json")) std::cout << json{{"id", id}, {"deleted", true}}.dump() << "\n";
  else std::printf("deleted run %lld\n", static_cast<long long>(id));
  return 0;
}

int Run(const Args& args) {
  const std::string action = args.positional().front();
  using Action = int (*)(db::Database&, const Args&);
  const std::pair<const char*, Action> actions[] = {{"list", List}, {"show", Show}, {"export", Export}, {"delete", Delete}};
  for (const auto& [name, run] : actions) {
    if (action != name) continue;
    db::Database database(ExistingDatabasePath(args), WithRunText());
    return run(database, args);
  }
  throw ConfigError("ACTION", "unknown runs action '" + action + "' (use list, show, export or delete)");
}

}  // namespace

Command RunsCommand() {
  return {"runs",
          "list, show, export or delete stored runs",
          "runs list|show ID|export ID|delete ID [options]",
          kSummary,
          RunsOptions(),
          {"vesseltune runs list --db data/vesseltune.db --scenario paper-case1 --sort itae_sum --json",
           "vesseltune runs export 12 --out run12.csv"},
          true,
          Run};
}

}  // namespace vt
