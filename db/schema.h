#pragma once
/// The schema and its forward migrations (the habit of MapLibre's
/// offline_database.cpp): a switch on PRAGMA user_version whose cases fall
/// through, all applied in one write transaction that ends by setting the new
/// version, so a crash mid-migration leaves the old schema intact.
#include "run_text.h"
#include "sqlite.h"

namespace db {

/// Brings the file to kSchemaVersion. Throws SchemaTooNewError (nothing
/// changed) for a newer file. Safe when several connections open at once: the
/// version is read again under the write lock. `run_text` fills the runs'
/// stored text (version 6); nullptr leaves it empty.
void Migrate(Connection& c, RunTextFormat run_text);

/// The complete schema of version 1 (runs, tags, series, comparisons): the
/// oldest version migrations start from, so an empty file and an old file
/// take the same path through versions 2 and 3.
extern const char* const kSchemaV1;

}  // namespace db
