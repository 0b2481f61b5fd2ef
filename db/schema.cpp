#include "schema.h"

#include "database.h"
#include "run_text.h"

namespace db {

const char* const kSchemaV1 = R"sql(
CREATE TABLE runs (
  id             INTEGER PRIMARY KEY AUTOINCREMENT,
  created_at     INTEGER NOT NULL,          -- Unix ms, UTC
  scenario       TEXT    NOT NULL,
  scenario_json  TEXT    NOT NULL,
  controller     TEXT    NOT NULL,
  params_json    TEXT    NOT NULL,
  engine_version TEXT    NOT NULL,
  status         TEXT    NOT NULL,
  metrics_json   TEXT    NOT NULL,
  itae_x         REAL    NOT NULL,
  itae_y         REAL    NOT NULL,
  itae_psi       REAL    NOT NULL,
  itae_sum       REAL    NOT NULL,
  wall_ms        REAL    NOT NULL,
  samples        INTEGER NOT NULL
);
CREATE INDEX runs_by_created ON runs(created_at, id);
CREATE INDEX runs_by_itae_sum ON runs(itae_sum, id);
CREATE INDEX runs_by_scenario ON runs(scenario, created_at, id);
CREATE INDEX runs_by_controller ON runs(controller, created_at, id);

CREATE TABLE run_tags (
  run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  tag    TEXT    NOT NULL,
  PRIMARY KEY (run_id, tag)
) WITHOUT ROWID;
CREATE INDEX run_tags_by_tag ON run_tags(tag, run_id);

-- One row per channel: little-endian IEEE-754 float64 samples, the channel's
-- name and sample count beside them, so a plot reads only the channels it shows.
CREATE TABLE run_series (
  run_id  INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  channel INTEGER NOT NULL,
  name    TEXT    NOT NULL,
  samples INTEGER NOT NULL,
  data    BLOB    NOT NULL,
  UNIQUE (run_id, channel)
);

CREATE TABLE comparisons (
  id         INTEGER PRIMARY KEY AUTOINCREMENT,
  created_at INTEGER NOT NULL,
  label      TEXT    NOT NULL DEFAULT '',
  spec_json  TEXT    NOT NULL
);
CREATE TABLE comparison_runs (
  comparison_id INTEGER NOT NULL REFERENCES comparisons(id) ON DELETE CASCADE,
  position      INTEGER NOT NULL,
  run_id        INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  PRIMARY KEY (comparison_id, position)
);
CREATE INDEX comparison_runs_by_run ON comparison_runs(run_id);
)sql";

namespace {

// Version 2: run labels and channel counts, tuning jobs and their evaluations.
const char* const kMigrationV2 = R"sql(
ALTER TABLE runs ADD COLUMN label TEXT NOT NULL DEFAULT '';
ALTER TABLE runs ADD COLUMN channels INTEGER NOT NULL DEFAULT 0;
UPDATE runs SET channels = (SELECT count(*) FROM run_series WHERE run_series.run_id = runs.id);
CREATE INDEX runs_by_label ON runs(label, created_at, id);

CREATE TABLE tuning_jobs (
  id               INTEGER PRIMARY KEY AUTOINCREMENT,
  label            TEXT    NOT NULL DEFAULT '',
  spec_json        TEXT    NOT NULL,
  status           TEXT    NOT NULL CHECK (status IN
                     ('queued','running','done','failed','cancelled','interrupted')),
  error            TEXT    NOT NULL DEFAULT '',
  result_json      TEXT    NOT NULL DEFAULT '',
  created_at       INTEGER NOT NULL,
  started_at       INTEGER,
  finished_at      INTEGER,
  updated_at       INTEGER NOT NULL,
  evaluations      INTEGER NOT NULL DEFAULT 0,
  best_objective   REAL,
  best_params_json TEXT    NOT NULL DEFAULT '',
  best_index       INTEGER,
  best_run_id      INTEGER REFERENCES runs(id) ON DELETE SET NULL
);
CREATE INDEX tuning_jobs_by_label ON tuning_jobs(label, id);
CREATE INDEX tuning_jobs_by_status ON tuning_jobs(status);
CREATE INDEX tuning_jobs_by_best_run ON tuning_jobs(best_run_id);

CREATE TABLE evaluations (
  job_id       INTEGER NOT NULL REFERENCES tuning_jobs(id) ON DELETE CASCADE,
  idx          INTEGER NOT NULL,
  params_json  TEXT    NOT NULL,
  objective    REAL    NOT NULL,
  metrics_json TEXT    NOT NULL,
  run_id       INTEGER REFERENCES runs(id) ON DELETE SET NULL,
  created_at   INTEGER NOT NULL,
  PRIMARY KEY (job_id, idx)
);
CREATE INDEX evaluations_by_run ON evaluations(run_id);
)sql";

// Version 3: the process that runs a job, for start-up recovery (db/job_owner.h).
// Jobs running under version 2 have no owner and count as gone.
const char* const kMigrationV3 = R"sql(
ALTER TABLE tuning_jobs ADD COLUMN owner TEXT NOT NULL DEFAULT '';
)sql";

// Version 4: user scenarios by name (db/scenario_rows.h). Runs keep their own
// copy of the scenario as it ran, so no run refers to this table.
const char* const kMigrationV4 = R"sql(
CREATE TABLE scenarios (
  name       TEXT    PRIMARY KEY,
  spec_json  TEXT    NOT NULL,
  created_at INTEGER NOT NULL,
  updated_at INTEGER NOT NULL
) WITHOUT ROWID;
)sql";

// Version 5: how each series row is stored (db/series_codec.h). Rows written
// before are raw float64 and keep being read as they are (encoding 0).
const char* const kMigrationV5 = R"sql(
ALTER TABLE run_series ADD COLUMN encoding INTEGER NOT NULL DEFAULT 0;
)sql";

// Version 6: each run's API text stored beside it (db/run_text.h), filled for
// the runs already stored. A change to a run's columns or tags by any other
// writer (the program itself rewrites the text afterwards) empties the text,
// so that it is formatted again when read rather than served stale.
const char* const kMigrationV6 = R"sql(
ALTER TABLE runs ADD COLUMN api_item_json TEXT NOT NULL DEFAULT '';
ALTER TABLE runs ADD COLUMN api_detail_json TEXT NOT NULL DEFAULT '';
CREATE TRIGGER runs_text_stale
  AFTER UPDATE OF created_at, label, scenario, scenario_json, controller, params_json, engine_version, status,
                  metrics_json, itae_x, itae_y, itae_psi, itae_sum, wall_ms, samples, channels ON runs
  BEGIN UPDATE runs SET api_item_json = '', api_detail_json = '' WHERE id = NEW.id; END;
CREATE TRIGGER run_tags_added_text_stale AFTER INSERT ON run_tags
  BEGIN UPDATE runs SET api_item_json = '', api_detail_json = '' WHERE id = NEW.run_id AND api_item_json <> ''; END;
CREATE TRIGGER run_tags_removed_text_stale AFTER DELETE ON run_tags
  BEGIN UPDATE runs SET api_item_json = '', api_detail_json = '' WHERE id = OLD.run_id AND api_item_json <> ''; END;
)sql";

}  // namespace

void Migrate(Connection& c, RunTextFormat run_text) {
  const int seen = static_cast<int>(c.QueryInt("PRAGMA user_version"));
  if (seen > kSchemaVersion) throw SchemaTooNewError(seen, kSchemaVersion);
  if (seen == kSchemaVersion) return;  // the common case: no write lock taken
  Transaction tx(c);
  const int version = static_cast<int>(c.QueryInt("PRAGMA user_version"));
  if (version > kSchemaVersion) throw SchemaTooNewError(version, kSchemaVersion);
  switch (version) {
    case 0:
      c.Exec(kSchemaV1);
      [[fallthrough]];
    case 1:
      c.Exec(kMigrationV2);
      [[fallthrough]];
    case 2:
      c.Exec(kMigrationV3);
      [[fallthrough]];
    case 3:
      c.Exec(kMigrationV4);
      [[fallthrough]];
    case 4:
      c.Exec(kMigrationV5);
      [[fallthrough]];
    case 5:
      c.Exec(kMigrationV6);
      FillMissingRunTexts(c, run_text);
      [[fallthrough]];
    default:
      break;
  }
  c.Exec("PRAGMA user_version = " + std::to_string(kSchemaVersion));
  tx.Commit();
}

}  // namespace db
