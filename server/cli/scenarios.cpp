// vesseltune scenarios [list|add|show|delete]: the built-in scenarios and the
// stored ones, in a local database (--db) or on a server (--server), with the
// bodies of the API's /api/scenarios routes as --json output.
#include <cstdio>
#include <iostream>

#include "db/scenario_rows.h"
#include "engine/config_error.h"
#include "engine/scenario.h"
#include "server/cli/commands.h"
#include "server/cli/common.h"
#include "server/cli/remote_tuning.h"
#include "server/codec/error_json.h"
#include "server/store/scenario_storage.h"
#include "server/store/run_storage.h"

namespace vt {
namespace {

constexpr const char* kSummary =
    "Lists the built-in and stored scenarios, stores one from a JSON file (docs/scenarios.md), shows or\n"
    "deletes one. Without --db or --server, list and show know the built-ins only.\n"
    "  vesseltune scenarios [list] [--db PATH|--server URL] [--json]\n"
    "  vesseltune scenarios add FILE [--name N] [--db PATH|--server URL] [--json]\n"
    "  vesseltune scenarios show NAME [--db PATH|--server URL] [--json]\n"
    "  vesseltune scenarios delete NAME [--db PATH|--server URL]";

std::vector<OptionSpec> ScenariosOptions() {
  return {
      {"db", true, false, "SQLite database of the stored scenarios (add creates it; the others read it)",
       "$VESSELTUNE_DB"},
      {"server", true, false, "use this vesseltune server's stored scenarios (URL) instead of a database"},
      {"token", true, false, "Bearer token for --server", "$VESSELTUNE_TOKEN"},
      {"name", true, false, "add: store under this name (instead of the file's \"name\")"},
      {"json", false, false, "print the API's bodies: {\"items\": [...]} for list, the scenario for add and show"},
  };
}

/// Where stored scenarios live for this command: a server, a database, or none.
class ScenarioSource {
 public:
  ScenarioSource(const Args& args, bool writes) {
    if (args.Has("server")) {
      if (args.Has("db")) throw ConfigError("--db", "not with --server: the server reads its own database");
      server_ = RemoteServer{args.Get("server"), TokenFromArgs(args)};
    } else if (writes) {
      database_.emplace(DatabasePath(args), WithRunText());
    } else if (args.Has("db") || std::getenv("VESSELTUNE_DB") != nullptr) {
      database_.emplace(ExistingDatabasePath(args), WithRunText());
    }
  }

  json List() {
    if (server_) return GetServerJson(*server_, "/api/scenarios");
    if (database_) return ItemList(ListScenarioItems(*database_));
    json items = json::array();
    for (const std::string& name : ScenarioNames()) items.push_back(ScenarioItemJson(FindScenario(name), true));
    return ItemList(items);
  }

  json Show(const std::string& name) {
    if (server_) return GetServerJson(*server_, "/api/scenarios/" + name);
    if (IsBuiltinScenario(name)) return ScenarioItemJson(FindScenario(name), true);
    if (database_) {
      if (const auto row = db::GetScenario(database_->connection(), name)) {
        return ScenarioItemJson(ScenarioFromJson(json::parse(row->spec_json), ScenarioCatalog(), "scenario"), false, &*row);
      }
    }
    throw ApiError(ErrorCode::kNotFound, "no scenario '" + name + "'" + (database_ ? "" : " (without --db only the built-ins)"),
                   "NAME");
  }

  json Add(const json& body) {
    if (server_) return Remote([&] { return SendServerJson(*server_, "POST", "/api/scenarios", &body, 201); });
    const ScenarioCatalog stored(StoredScenarioLookup([this]() -> db::Database& { return *database_; }));
    const Scenario s = StoredScenarioFromBody(body, stored);
    if (!db::InsertScenario(database_->connection(), s.name, ScenarioToJson(s).dump())) {
      throw ApiError(ErrorCode::kConflict, "a scenario '" + s.name + "' exists already in " + database_->path(), "name");
    }
    return Show(s.name);
  }

  void Delete(const std::string& name) {
    if (IsBuiltinScenario(name)) {
      throw ApiError(ErrorCode::kForbidden, "'" + name + "' is a built-in scenario and cannot be deleted", "NAME");
    }
    if (server_) {
      Remote([&] { return SendServerJson(*server_, "DELETE", "/api/scenarios/" + name, nullptr, 204); });
      return;
    }
    if (!database_) throw ConfigError("--db", "is required to delete a stored scenario (or --server)");
    if (!db::DeleteScenario(database_->connection(), name)) {
      throw ApiError(ErrorCode::kNotFound, "no scenario '" + name + "' in " + database_->path(), "NAME");
    }
  }

 private:
  /// The server's field errors name the body's field ("scenario.name"), not a spec's.
  template <class F>
  json Remote(F call) {
    try {
      return call();
    } catch (const ConfigError& e) {
      const std::string f = e.field().rfind("spec.", 0) == 0 ? e.field().substr(5) : e.field();
      throw ConfigError(f, e.message());
    }
  }

  std::optional<RemoteServer> server_;
  std::optional<db::Database> database_;
};

std::string OneName(const Args& args, const char* action) {
  if (args.positional().size() != 2) throw ConfigError("NAME", std::string("scenarios ") + action + " needs one name");
  return args.positional()[1];
}

int List(const Args& args) {
  if (args.positional().size() > 1) throw ConfigError("NAME", "scenarios list takes no name (see scenarios show)");
  const json list = ScenarioSource(args, false).List();
  if (args.Has("json")) {
    std::cout << list.dump(2) << "\n";
    return 0;
  }
  for (const json& s : list["items"]) {
    std::printf("%-20s %-8s T=%g s h=%g s  %s\n", s.value("name", "").c_str(),
                s.value("builtin", true) ? "built-in" : "stored", s.value("T", 0.0), s.value("h", 0.0),
                s.value("description", "").c_str());
  }
  return 0;
}

int Show(const Args& args) {
  const json s = ScenarioSource(args, false).Show(OneName(args, "show"));
  std::cout << (args.Has("json") ? s.dump() : s.dump(2)) << "\n";
  return 0;
}

int Add(const Args& args) {
  const std::string file = OneName(args, "add");
  json body = ReadJsonFile(file, "FILE");
  if (!body.is_object()) throw ConfigError("FILE", "'" + file + "' must hold one scenario object");
  if (args.Has("name")) body["name"] = args.Get("name");
  const json s = ScenarioSource(args, true).Add(body);
  if (args.Has("json")) std::cout << s.dump() << "\n";
  else std::printf("stored scenario '%s'\n", s.value("name", "").c_str());
  return 0;
}

int Delete(const Args& args) {
  const std::string name = OneName(args, "delete");
  ScenarioSource(args, false).Delete(name);
  if (!args.Has("json")) std::printf("deleted scenario '%s'\n", name.c_str());
  return 0;
}

int Run(const Args& args) {
  if (args.Has("name") && (args.positional().empty() || args.positional().front() != "add")) {
    throw ConfigError("--name", "only applies to scenarios add");
  }
  if (args.positional().empty()) return List(args);
  const std::string action = args.positional().front();
  // Actions in one table; other files add theirs here (e.g. a sampler).
  const std::pair<const char*, int (*)(const Args&)> actions[] = {
      {"list", List}, {"add", Add}, {"show", Show}, {"delete", Delete}};
  for (const auto& [name, run] : actions) {
    if (action == name) return run(args);
  }
  throw ConfigError("ACTION", "unknown scenarios action '" + action + "' (use list, add, show or delete)");
}

}  // namespace

Command ScenariosCommand() {
  return {"scenarios",
          "list, add, show or delete scenarios (built-in and stored)",
          "scenarios [list|add FILE|show NAME|delete NAME] [options]",
          kSummary,
          ScenariosOptions(),
          {"vesseltune scenarios --json", "vesseltune scenarios add my-boat.json --db data/vesseltune.db",
           "vesseltune scenarios show my-boat --server http://127.0.0.1:8080 --json"},
          false,
          Run};
}

}  // namespace vt
