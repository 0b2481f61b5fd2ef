#pragma once
/// The API's JSON text of a run, stored beside its row: a listing and a run's
/// page copy the stored text instead of reading every column and formatting it
/// (docs/performance.md, "Reads"). The format belongs to the server's store
/// layer, which passes it in when it opens the file (OpenOptions::run_text,
/// server/store/run_storage.h `WithRunText`); the storage layer only calls it
/// when it writes a run (insert, new tags) and to fill rows that lack the text
/// (the version 6 migration). Opened without a format, rows are stored without
/// their text, and a read of such a row answers with an error.
///
/// A row whose text is empty (stored without a format, or changed by hand:
/// triggers empty the text when another program updates a run's columns or
/// tags) is formatted when read, with the same bytes.
#include <cstdint>
#include <optional>
#include <string>

#include "run.h"
#include "sqlite.h"

namespace db {

/// The run's text: without the scenario spec (a list item) or with it (the
/// run's own page). Must depend on nothing but the row.
using RunTextFormat = std::string (*)(const RunRow& run, bool include_scenario);

/// The row as stored, with its tags (ordered by tag); nullopt when it does not exist.
std::optional<RunRow> ReadRunRow(Connection& c, int64_t id);

/// Writes the run's two texts from its stored row and tags (inside the
/// caller's transaction). Nothing without a format.
void StoreRunTexts(Connection& c, int64_t id, RunTextFormat format);

/// Stores the texts of every run without one (the version 6 migration);
/// returns how many. Nothing without a format.
int64_t FillMissingRunTexts(Connection& c, RunTextFormat format);

}  // namespace db
