// vesseltune tunings list|show: the stored tuning jobs, from the database
// (--db, read only) or from a server (--server), as a table or as the JSON
// of GET /api/tunings and GET /api/tunings/{id}.
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>

#include "db/database.h"
#include "db/errors.h"
#include "engine/config_error.h"
#include "server/cli/commands.h"
#include "server/cli/common.h"
#include "server/cli/remote_tuning.h"
#include "server/codec/error_json.h"
#include "server/store/tuning_job_json.h"
#include "server/store/run_storage.h"

namespace vt {
namespace {

constexpr const char* kSummary =
    "Lists and shows the stored tuning jobs (from `vesseltune tune --db`, the server's POST /api/tunings\n"
    "or nightly), from a database or a server.\n"
    "  vesseltune tunings list [--label L] [--status S] [--limit N] [--cursor C] [--json]\n"
    "  vesseltune tunings show ID [--evaluations] [--json]";

std::vector<OptionSpec> TuningsOptions() {
  return {
      DatabaseOption("SQLite database holding the jobs (must exist)"),
      {"server", true, false, "read the jobs from this vesseltune server (URL) instead of a database"},
      {"token", true, false, "Bearer token for --server", "$VESSELTUNE_TOKEN"},
      {"json", false, false, "print JSON (list: {\"items\": [...], \"next_cursor\"}, as GET /api/tunings)"},
      {"label", true, false, "list: only jobs with this label"},
      {"status", true, false, "list: only jobs in this status (queued, running, done, failed, cancelled, interrupted)"},
      {"limit", true, false, "list: jobs per page, 1..1000", "50"},
      {"cursor", true, false, "list: the next_cursor of the previous page"},
      {"evaluations", false, false, "show: the job's evaluations too (first page, under \"evaluation_items\")"},
  };
}

/// The list filters as the API's query parameters.
std::map<std::string, std::string> ListParams(const Args& args) {
  std::map<std::string, std::string> params;
  for (const char* key : {"label", "status", "limit", "cursor"}) {
    if (args.Has(key)) params[key] = args.Get(key);
  }
  return params;
}

/// A page {"items": [...], "next_cursor"} and one job, from either source.
class JobSource {
 public:
  explicit JobSource(const Args& args) {
    if (args.Has("server")) {
      if (args.Has("db")) throw ConfigError("--db", "not with --server: the server reads its own database");
      server_ = RemoteServer{args.Get("server"), TokenFromArgs(args)};
    } else {
      database_.emplace(ExistingDatabasePath(args), WithRunText());
    }
  }

  json List(const std::map<std::string, std::string>& params) {
    if (server_) {
      return GetServerJson(*server_, "/api/tunings", {params.begin(), params.end()});
    }
    db::Page<db::JobRow> page;
    try {
      page = database_->ListJobs(db::JobQuery::FromParams(params));
    } catch (const db::FieldError& e) {
      throw ConfigError("--" + e.field(), e.message());
    }
    json items = json::array();
    for (const db::JobRow& job : page.items) items.push_back(TuningJobToJson(job));
    json out = ItemList(items);
    out["next_cursor"] = page.next_cursor.empty() ? json() : json(page.next_cursor);
    return out;
  }

  json Show(int64_t id, bool with_evaluations) {
    json job;
    if (server_) {
      job = GetServerJson(*server_, "/api/tunings/" + std::to_string(id));
      if (with_evaluations) job["evaluation_items"] = GetServerJson(*server_, job["links"]["evaluations"])["items"];
      return job;
    }
    const auto row = database_->GetJob(id);
    if (!row) throw ApiError(ErrorCode::kNotFound, "no tuning job " + std::to_string(id));
    job = TuningJobToJson(*row);
    if (with_evaluations) {
      json items = json::array();
      for (const db::EvaluationRow& e : database_->ListEvaluations(id, db::kDefaultPageSize, "").items) {
        items.push_back(StoredEvaluationToJson(e));
      }
      job["evaluation_items"] = items;
    }
    return job;
  }

 private:
  std::optional<RemoteServer> server_;
  std::optional<db::Database> database_;
};

std::string Text(const json& j, const char* key) {
  if (!j.contains(key) || j[key].is_null()) return "-";
  return j[key].is_string() ? j[key].get<std::string>() : j[key].dump();
}

int List(JobSource& source, const Args& args) {
  if (args.positional().size() > 1) throw ConfigError("ID", "tunings list takes no id");
  if (args.Has("evaluations")) throw ConfigError("--evaluations", "only applies to tunings show");
  const json page = source.List(ListParams(args));
  if (args.Has("json")) {
    std::cout << page.dump() << "\n";
    return 0;
  }
  std::printf("%6s  %-24s  %-11s  %-14s  %-12s  %6s  %12s\n", "id", "created", "status", "label", "controller",
              "evals", "best");
  for (const json& job : page.value("items", json::array())) {
    const json& spec = job.contains("spec") && job["spec"].is_object() ? job["spec"] : json::object();
    const json& best = job.contains("best") && job["best"].is_object() ? job["best"] : json::object();
    std::printf("%6s  %-24s  %-11s  %-14s  %-12s  %6s  %12s\n", Text(job, "id").c_str(),
                Text(job, "created_at").c_str(), Text(job, "status").c_str(), Text(job, "label").c_str(),
                Text(spec, "controller").c_str(), Text(job, "evaluations").c_str(), Text(best, "objective").c_str());
  }
  if (page.contains("next_cursor") && page["next_cursor"].is_string()) {
    std::printf("more: --cursor '%s'\n", page["next_cursor"].get<std::string>().c_str());
  }
  return 0;
}

int Show(JobSource& source, const Args& args) {
  const int64_t id = IdArgument(args, "tunings show needs one job id");
  for (const char* filter : {"label", "status", "limit", "cursor"}) {
    if (args.Has(filter)) throw ConfigError(std::string("--") + filter, "only applies to tunings list");
  }
  const json job = source.Show(id, args.Has("evaluations"));
  std::cout << (args.Has("json") ? job.dump() : job.dump(2)) << "\n";
  return 0;
}

int Run(const Args& args) {
  const std::string action = args.positional().front();
  using Action = int (*)(JobSource&, const Args&);
  const std::pair<const char*, Action> actions[] = {{"list", List}, {"show", Show}};
  for (const auto& [name, run] : actions) {
    if (action != name) continue;
    JobSource source(args);
    return run(source, args);
  }
  throw ConfigError("ACTION", "unknown tunings action '" + action + "' (use list or show)");
}

}  // namespace

Command TuningsCommand() {
  return {"tunings",
          "list or show stored tuning jobs (local database or a server)",
          "tunings list|show ID [options]",
          kSummary,
          TuningsOptions(),
          {"vesseltune tunings list --db data/vesseltune.db --status done --json",
           "vesseltune tunings show 3 --server http://127.0.0.1:8080"},
          true,
          Run};
}

}  // namespace vt
