// Runs, their series and comparisons.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <set>

#include "channel_reader.h"
#include "cursor.h"
#include "disk_reserve.h"
#include "database.h"
#include "decimate.h"
#include "run_text.h"
#include "series_codec.h"
#include "series_spool.h"

namespace db {
namespace {

constexpr const char* kRunColumns =
    "id, created_at, label, scenario, scenario_json, controller, params_json, engine_version, status, metrics_json, "
    "itae_x, itae_y, itae_psi, itae_sum, wall_ms, samples, channels";
// A listing never shows the scenario spec (the largest column): not read at all.
constexpr const char* kListColumns =
    "id, created_at, label, scenario, '', controller, params_json, engine_version, status, metrics_json, "
    "itae_x, itae_y, itae_psi, itae_sum, wall_ms, samples, channels";

// Non-finite ITAE (a diverged run) sorts after every finite one ascending;
// SQLite would store NaN as NULL, which has no place in a keyset order.
double SortableItae(double v) { return std::isfinite(v) ? v : HUGE_VAL; }

RunRow ReadRunColumns(const Statement& s) {
  RunRow r;
  r.id = s.Int(0);
  r.created_at_ms = s.Int(1);
  r.label = s.Text(2);
  r.scenario = s.Text(3);
  r.scenario_json = s.Text(4);
  r.controller = s.Text(5);
  r.params_json = s.Text(6);
  r.engine_version = s.Text(7);
  r.status = s.Text(8);
  r.metrics_json = s.Text(9);
  r.itae = {s.Double(10), s.Double(11), s.Double(12)};
  r.itae_sum = s.Double(13);
  r.wall_ms = s.Double(14);
  r.samples = s.Int(15);
  r.channels = s.Int(16);
  return r;
}

std::vector<std::string> ReadTags(Connection& c, int64_t run_id) {
  auto q = c.Prepare("SELECT tag FROM run_tags WHERE run_id = ? ORDER BY tag");
  q->Bind(1, run_id);
  std::vector<std::string> tags;
  while (q->Step()) tags.push_back(q->Text(0));
  return tags;
}

void ValidateSeries(const SeriesView& s) {
  if (s.names.size() != s.channels.size()) {
    throw FieldError("series", std::to_string(s.names.size()) + " names for " + std::to_string(s.channels.size()) +
                                   " channels");
  }
  std::set<std::string> seen;
  for (size_t i = 0; i < s.names.size(); ++i) {
    if (s.names[i].empty()) throw FieldError("series", "channel " + std::to_string(i) + " has no name");
    if (!seen.insert(s.names[i]).second) throw FieldError("series", "channel '" + s.names[i] + "' appears twice");
    if (s.channels[i].size() != s.channels[0].size()) {
      throw FieldError("series", "channel '" + s.names[i] + "' has " + std::to_string(s.channels[i].size()) +
                                     " samples, '" + s.names[0] + "' has " + std::to_string(s.channels[0].size()));
    }
  }
}

// The stored form of a channel: little-endian float64. On a little-endian
// host that is the array itself, bound without a copy.
void BindChannel(Statement& s, int index, std::span<const double> values, std::vector<uint64_t>* scratch) {
  if constexpr (std::endian::native == std::endian::little) {
    s.BindBlob(index, values.data(), values.size_bytes());
  } else {
    scratch->resize(values.size());
    for (size_t i = 0; i < values.size(); ++i) (*scratch)[i] = __builtin_bswap64(std::bit_cast<uint64_t>(values[i]));
    s.BindBlob(index, scratch->data(), values.size_bytes());
  }
}

Series ReadChannels(Connection& c, const std::vector<ChannelRef>& refs) {
  Series series;
  ChannelReader reader(c);
  for (const ChannelRef& ref : refs) {
    reader.Open(ref);
    std::vector<double> values(static_cast<size_t>(ref.samples));
    reader.Read(0, values);
    series.names.push_back(ref.name);
    series.channels.push_back(std::move(values));
  }
  return series;
}

bool RunExists(Connection& c, int64_t id) {
  auto q = c.Prepare("SELECT 1 FROM runs WHERE id = ?");
  q->Bind(1, id);
  return q->Step();
}

struct SortSpec {
  std::string name;    // as given, with its '-'
  std::string column;  // whitelisted column: never user text in SQL
  bool descending;
  // created_at and id are integer columns: their cursor keys bind as integers.
  bool IntegerKey() const { return column == "created_at" || column == "id"; }
};

SortSpec ParseSort(const std::string& sort) {
  static const std::pair<const char*, const char*> kColumns[] = {
      {"created", "created_at"}, {"itae_sum", "itae_sum"}, {"itae_x", "itae_x"},
      {"itae_y", "itae_y"},      {"itae_psi", "itae_psi"}, {"id", "id"},
  };
  const bool desc = !sort.empty() && sort[0] == '-';
  const std::string key = desc ? sort.substr(1) : sort;
  for (const auto& [name, column] : kColumns) {
    if (key == name) return {sort, column, desc};
  }
  throw FieldError("sort", "unknown sort field '" + key +
                               "' (use created, itae_sum, itae_x, itae_y, itae_psi or id, '-' for descending)");
}

// WHERE clauses with positional parameters; values bound afterwards.
struct Where {
  std::string sql;
  std::vector<std::string> texts;
  std::vector<int64_t> ints;
  std::vector<bool> is_text;
  void Add(const std::string& clause, const std::string& v) {
    sql += (sql.empty() ? " WHERE " : " AND ") + clause;
    texts.push_back(v);
    is_text.push_back(true);
    ints.push_back(0);
  }
  void Add(const std::string& clause, int64_t v) {
    sql += (sql.empty() ? " WHERE " : " AND ") + clause;
    texts.emplace_back();
    is_text.push_back(false);
    ints.push_back(v);
  }
  int BindAll(Statement& s) const {
    for (size_t i = 0; i < is_text.size(); ++i) {
      if (is_text[i]) s.Bind(static_cast<int>(i + 1), texts[i]);
      else s.Bind(static_cast<int>(i + 1), ints[i]);
    }
    return static_cast<int>(is_text.size());
  }
};

Where FilterClauses(const RunFilter& f) {
  Where w;
  if (f.scenario) w.Add("scenario = ?", *f.scenario);
  if (f.controller) w.Add("controller = ?", *f.controller);
  if (f.label) w.Add("label = ?", *f.label);
  if (f.status) w.Add("status = ?", *f.status);
  if (f.tag) w.Add("id IN (SELECT run_id FROM run_tags WHERE tag = ?)", *f.tag);
  if (f.created_from_ms) w.Add("created_at >= ?", *f.created_from_ms);
  if (f.created_to_ms) w.Add("created_at < ?", *f.created_to_ms);
  return w;
}

// A listing's SELECT with its filters, cursor and order, and how to bind it.
struct ListStatement {
  SortSpec sort;
  Where where;
  std::optional<Cursor> cursor;
  int limit{0};
  std::string sql;
  void Bind(Statement& s) const {
    int n = where.BindAll(s);
    if (cursor) {
      if (sort.IntegerKey()) s.Bind(++n, static_cast<int64_t>(cursor->key));
      else s.Bind(++n, cursor->key);
      s.Bind(++n, cursor->id);
    }
    s.Bind(++n, static_cast<int64_t>(limit) + 1);  // one more: is there a next page
  }
};

// columns: the SELECT's columns, or nullptr for id, the sort column and the stored list item text.
ListStatement PrepareList(const RunQuery& query, const char* columns) {
  ListStatement l{ParseSort(query.sort), FilterClauses(query.filter), std::nullopt, query.limit, ""};
  if (query.limit < 1 || query.limit > kMaxPageSize) {
    throw FieldError("limit", "must be in [1, " + std::to_string(kMaxPageSize) + "]");
  }
  if (!query.cursor.empty()) l.cursor = DecodeCursor(query.cursor, l.sort.name);
  l.sql = "SELECT ";
  if (columns) l.sql += columns;
  else l.sql += "id, " + l.sort.column + ", api_item_json";
  l.sql += " FROM runs" + l.where.sql;
  if (l.cursor) {
    l.sql += (l.where.sql.empty() ? " WHERE " : " AND ");
    l.sql += "(" + l.sort.column + ", id) " + (l.sort.descending ? "<" : ">") + " (?, ?)";
  }
  const char* dir = l.sort.descending ? " DESC" : " ASC";
  l.sql += " ORDER BY " + l.sort.column + dir + ", id" + dir + " LIMIT ?";
  return l;
}

}  // namespace

std::optional<RunRow> ReadRunRow(Connection& c, int64_t id) {
  std::optional<RunRow> row;
  {
    auto q = c.Prepare(std::string("SELECT ") + kRunColumns + " FROM runs WHERE id = ?");
    q->Bind(1, id);
    if (!q->Step()) return std::nullopt;
    row = ReadRunColumns(*q);
  }
  row->tags = ReadTags(c, id);
  return row;
}

namespace {

// Each channel's row with a zero blob of its size, then its bytes written
// into it a block at a time (SQLite writes a zeroblob's pages as they are
// filled: nothing of the size of the blob is held in memory).
void InsertSpooledSeries(Connection& c, int64_t run_id, const SeriesSpool& spool) {
  for (size_t ch = 0; ch < spool.names().size(); ++ch) {
    int64_t rowid;
    {
      auto q = c.Prepare(
          "INSERT INTO run_series (run_id, channel, name, samples, data, encoding) VALUES (?, ?, ?, ?, zeroblob(?), ?)");
      q->Bind(1, run_id);
      q->Bind(2, static_cast<int64_t>(ch));
      q->Bind(3, spool.names()[ch]);
      q->Bind(4, static_cast<int64_t>(spool.samples()));
      q->Bind(5, static_cast<int64_t>(spool.blob_bytes(ch)));
      q->Bind(6, static_cast<int64_t>(spool.encoding(ch)));
      q->Run();
      rowid = c.LastInsertId();
    }
    sqlite3_blob* blob = nullptr;
    Check(c.handle(), sqlite3_blob_open(c.handle(), "main", "run_series", "data", rowid, 1, &blob), "write series");
    try {
      spool.WriteBlob(ch, blob);
    } catch (...) {
      sqlite3_blob_close(blob);
      throw;
    }
    Check(c.handle(), sqlite3_blob_close(blob), "write series");
  }
}

}  // namespace

int64_t Database::InsertRun(const NewRun& run) {
  Transaction tx(conn_);
  const int64_t id = InsertRunLocked(run);
  tx.Commit();
  return id;
}

int64_t Database::InsertRunLocked(const NewRun& run) {
  if (run.spooled && !run.series.channels.empty()) throw FieldError("series", "both spooled and given");
  if (!run.spooled) ValidateSeries(run.series);
  const size_t channels = run.spooled ? run.spooled->names().size() : run.series.channels.size();
  const int64_t samples = run.spooled ? static_cast<int64_t>(run.spooled->samples())
                          : run.series.channels.empty() ? 0
                                                        : static_cast<int64_t>(run.series.channels[0].size());
  // A diverged run's ITAE covers only the time before it diverged (0 when that
  // was the first step): it sorts last whatever its value.
  const bool diverged = run.status == "diverged";
  const auto key = [diverged](double v) { return diverged ? HUGE_VAL : SortableItae(v); };
  const std::array<double, 3> itae = {key(run.itae[0]), key(run.itae[1]), key(run.itae[2])};
  int64_t id;
  {
    auto q = conn_.Prepare(
        "INSERT INTO runs (created_at, label, scenario, scenario_json, controller, params_json, engine_version, "
        "status, metrics_json, itae_x, itae_y, itae_psi, itae_sum, wall_ms, samples, channels) "
        "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    q->Bind(1, run.created_at_ms.value_or(NowMs()));
    q->Bind(2, run.label);
    q->Bind(3, run.scenario);
    q->Bind(4, run.scenario_json);
    q->Bind(5, run.controller);
    q->Bind(6, run.params_json);
    q->Bind(7, run.engine_version);
    q->Bind(8, run.status);
    q->Bind(9, run.metrics_json);
    q->Bind(10, itae[0]);
    q->Bind(11, itae[1]);
    q->Bind(12, itae[2]);
    q->Bind(13, SortableItae(itae[0] + itae[1] + itae[2]));
    q->Bind(14, std::isfinite(run.wall_ms) ? run.wall_ms : 0.0);
    q->Bind(15, samples);
    q->Bind(16, static_cast<int64_t>(channels));
    q->Run();
    id = conn_.LastInsertId();
  }
  for (const std::string& tag : run.tags) {
    auto q = conn_.Prepare("INSERT OR IGNORE INTO run_tags (run_id, tag) VALUES (?, ?)");
    q->Bind(1, id);
    q->Bind(2, tag);
    q->Run();
  }
  // From the row as stored (the sort keys as they were clamped), like a read would format it.
  StoreRunTexts(conn_, id, run_text_);
  if (run.spooled) {
    InsertSpooledSeries(conn_, id, *run.spooled);
    return id;
  }
  std::vector<uint64_t> scratch;
  EncodedSeries encoded_here;
  const EncodedSeries* encoded = run.encoded;
  if (!encoded && run.series_encoding != SeriesEncoding::kRawFloat64) {
    encoded_here = EncodeSeries(run.series, run.series_encoding);
    encoded = &encoded_here;
  }
  if (encoded && encoded->blobs.size() != run.series.channels.size()) {
    throw FieldError("series", "encoded for another number of channels");
  }
  for (size_t c = 0; c < run.series.channels.size(); ++c) {
    auto q = conn_.Prepare(
        "INSERT INTO run_series (run_id, channel, name, samples, data, encoding) VALUES (?, ?, ?, ?, ?, ?)");
    q->Bind(1, id);
    q->Bind(2, static_cast<int64_t>(c));
    q->Bind(3, run.series.names[c]);
    q->Bind(4, samples);
    if (encoded) {
      q->BindBlob(5, encoded->blobs[c].data(), encoded->blobs[c].size());
      q->Bind(6, static_cast<int64_t>(encoded->encodings[c]));
    } else {
      BindChannel(*q, 5, run.series.channels[c], &scratch);
      q->Bind(6, int64_t{0});
    }
    q->Run();
  }
  return id;
}

std::optional<RunRow> Database::GetRun(int64_t id) {
  Transaction tx(conn_, Transaction::kRead);
  std::optional<RunRow> row = ReadRunRow(conn_, id);
  tx.Commit();
  return row;
}

Page<RunRow> Database::ListRuns(const RunQuery& query) {
  ListStatement list = PrepareList(query, kListColumns);
  Transaction tx(conn_, Transaction::kRead);
  Page<RunRow> page;
  bool more = false;
  {
    auto q = conn_.Prepare(list.sql);
    list.Bind(*q);
    while (q->Step()) {
      if (static_cast<int>(page.items.size()) == query.limit) {
        more = true;
        break;
      }
      page.items.push_back(ReadRunColumns(*q));
    }
  }
  for (RunRow& r : page.items) r.tags = ReadTags(conn_, r.id);
  tx.Commit();
  if (more) {
    const RunRow& last = page.items.back();
    double key = 0;
    if (list.sort.column == "created_at") key = static_cast<double>(last.created_at_ms);
    else if (list.sort.column == "id") key = static_cast<double>(last.id);
    else if (list.sort.column == "itae_sum") key = last.itae_sum;
    else if (list.sort.column == "itae_x") key = last.itae[0];
    else if (list.sort.column == "itae_y") key = last.itae[1];
    else key = last.itae[2];
    page.next_cursor = EncodeCursor(list.sort.name, key, last.id);
  }
  return page;
}

std::string Database::AppendRunTexts(const RunQuery& query, std::string& items) {
  // Only what the page returns: the id and sort key (for the cursor) and the stored text.
  ListStatement list = PrepareList(query, nullptr);
  const bool whole_key = list.sort.IntegerKey();
  const size_t start = items.size();
  Transaction tx(conn_, Transaction::kRead);
  int count = 0;
  int64_t last_id = 0;
  double last_key = 0;
  bool more = false;
  // Rows without a stored text: where each goes, formatted after the scan.
  std::vector<std::pair<size_t, int64_t>> unformatted;
  {
    auto q = conn_.Prepare(list.sql);
    list.Bind(*q);
    while (q->Step()) {
      if (count == query.limit) {
        more = true;
        break;
      }
      if (count++) items += ',';
      last_id = q->Int(0);
      last_key = whole_key ? static_cast<double>(q->Int(1)) : q->Double(1);
      const std::string_view text = q->TextView(2);
      if (text.empty()) unformatted.emplace_back(items.size(), last_id);
      else items += text;
    }
  }
  if (!unformatted.empty()) {
    const RunTextFormat format = run_text_;
    if (!format) throw std::logic_error("AppendRunTexts: a run has no stored text and the file was opened without a format");
    std::string filled;
    size_t copied = start;
    for (const auto& [at, id] : unformatted) {
      filled.append(items, copied, at - copied);
      copied = at;
      if (const std::optional<RunRow> row = ReadRunRow(conn_, id)) filled += format(*row, false);
    }
    filled.append(items, copied, std::string::npos);
    items.replace(start, std::string::npos, filled);
  }
  tx.Commit();
  return more ? EncodeCursor(list.sort.name, last_key, last_id) : std::string();
}

std::optional<std::string> Database::GetRunText(int64_t id, bool include_scenario) {
  {
    auto q = conn_.Prepare(include_scenario ? "SELECT api_detail_json FROM runs WHERE id = ?"
                                            : "SELECT api_item_json FROM runs WHERE id = ?");
    q->Bind(1, id);
    if (!q->Step()) return std::nullopt;
    std::string text = q->Text(0);
    if (!text.empty()) return text;
  }
  const RunTextFormat format = run_text_;
  if (!format) throw std::logic_error("GetRunText: the run has no stored text and the file was opened without a format");
  Transaction tx(conn_, Transaction::kRead);
  const std::optional<RunRow> row = ReadRunRow(conn_, id);
  tx.Commit();
  if (!row) return std::nullopt;
  return format(*row, include_scenario);
}

int64_t Database::CountRuns(const RunFilter& filter) {
  const Where where = FilterClauses(filter);
  auto q = conn_.Prepare("SELECT count(*) FROM runs" + where.sql);
  where.BindAll(*q);
  return q->Step() ? q->Int(0) : 0;
}

std::optional<Series> Database::GetSeries(int64_t run_id, const std::vector<std::string>& channels) {
  Transaction tx(conn_, Transaction::kRead);
  if (!RunExists(conn_, run_id)) return std::nullopt;
  Series s = ReadChannels(conn_, SelectChannels(ChannelRefs(conn_, run_id), channels));
  tx.Commit();
  return s;
}

std::optional<DecimatedSeries> Database::GetSeriesDecimated(int64_t run_id, const std::vector<std::string>& channels,
                                                            size_t max_points, std::optional<TimeWindow> window) {
  Transaction tx(conn_, Transaction::kRead);
  if (!RunExists(conn_, run_id)) return std::nullopt;
  const std::vector<ChannelRef> all = ChannelRefs(conn_, run_id);
  const std::vector<ChannelRef> refs = SelectChannels(all, channels);
  DecimatedSeries out;
  out.source_samples = all.empty() ? 0 : static_cast<size_t>(all.front().samples);

  ChannelReader reader(conn_);
  std::vector<double> t;  // the time stamps of every sample; indices when there is no "t"
  if (auto it = std::find_if(all.begin(), all.end(), [](const ChannelRef& r) { return r.name == "t"; });
      it != all.end()) {
    reader.Open(*it);
    t.resize(static_cast<size_t>(it->samples));
    reader.Read(0, t);
  } else if (window) {
    throw FieldError("t_from", "this run has no time channel to window");
  }
  // The samples [first, last) to decimate: all, or those inside the window (t is ascending).
  size_t first = 0, last = out.source_samples;
  if (window) {
    first = static_cast<size_t>(std::lower_bound(t.begin(), t.end(), window->t_from) - t.begin());
    last = static_cast<size_t>(std::upper_bound(t.begin(), t.end(), window->t_to) - t.begin());
    if (last < first) last = first;
  }
  out.decimated = last - first > std::max<size_t>(max_points, 2);
  // Each channel streamed through a small buffer: decimating never holds a
  // whole channel, so the cost is the read itself.
  std::vector<double> chunk(8192);
  for (const ChannelRef& ref : refs) {
    reader.Open(ref);
    const size_t end = std::min(last, static_cast<size_t>(ref.samples));
    const size_t begin = std::min(first, end);
    MinMaxDecimator decimator(end - begin, max_points);
    for (size_t at = begin; at < end; at += chunk.size()) {
      const std::span<double> part(chunk.data(), std::min(chunk.size(), end - at));
      reader.Read(at, part);
      decimator.Add(part);
    }
    decimator.Finish();
    DecimatedChannel dc;
    dc.name = ref.name;
    dc.values = decimator.values();
    dc.t.reserve(dc.values.size());
    for (size_t i : decimator.indices()) {
      const size_t k = begin + i;
      dc.t.push_back(k < t.size() ? t[k] : static_cast<double>(k));
    }
    out.channels.push_back(std::move(dc));
  }
  tx.Commit();
  return out;
}

bool Database::SetRunTags(int64_t id, const std::vector<std::string>& tags) {
  Transaction tx(conn_);
  {
    auto q = conn_.Prepare("SELECT 1 FROM runs WHERE id = ?");
    q->Bind(1, id);
    if (!q->Step()) return false;
  }
  {
    auto q = conn_.Prepare("DELETE FROM run_tags WHERE run_id = ?");
    q->Bind(1, id);
    q->Run();
  }
  for (const std::string& tag : tags) {
    auto q = conn_.Prepare("INSERT OR IGNORE INTO run_tags (run_id, tag) VALUES (?, ?)");
    q->Bind(1, id);
    q->Bind(2, tag);
    q->Run();
  }
  StoreRunTexts(conn_, id, run_text_);
  tx.Commit();
  return true;
}

bool Database::DeleteRun(int64_t id) {
  const auto once = [&] {
    Transaction tx(conn_);
    const bool deleted = conn_.RunForId("DELETE FROM runs WHERE id = ?", id) > 0;
    tx.Commit();
    return deleted;
  };
  // A full disk: deleting is how space comes back, so it must work then.
  return WithDiskReserve(path_, once);
}

int64_t Database::InsertComparison(const std::string& label, const std::string& spec_json,
                                   const std::vector<int64_t>& run_ids) {
  Transaction tx(conn_);
  for (size_t i = 0; i < run_ids.size(); ++i) {
    if (!RunExists(conn_, run_ids[i])) {
      throw FieldError("run_ids[" + std::to_string(i) + "]", "run " + std::to_string(run_ids[i]) + " does not exist");
    }
  }
  int64_t id;
  {
    auto q = conn_.Prepare("INSERT INTO comparisons (created_at, label, spec_json) VALUES (?, ?, ?)");
    q->Bind(1, NowMs());
    q->Bind(2, label);
    q->Bind(3, spec_json);
    q->Run();
    id = conn_.LastInsertId();
  }
  for (size_t i = 0; i < run_ids.size(); ++i) {
    auto q = conn_.Prepare("INSERT INTO comparison_runs (comparison_id, position, run_id) VALUES (?, ?, ?)");
    q->Bind(1, id);
    q->Bind(2, static_cast<int64_t>(i));
    q->Bind(3, run_ids[i]);
    q->Run();
  }
  tx.Commit();
  return id;
}

namespace {

std::vector<int64_t> ComparisonRunIds(Connection& c, int64_t id) {
  auto q = c.Prepare("SELECT run_id FROM comparison_runs WHERE comparison_id = ? ORDER BY position");
  q->Bind(1, id);
  std::vector<int64_t> ids;
  while (q->Step()) ids.push_back(q->Int(0));
  return ids;
}

ComparisonRow ReadComparison(const Statement& s) {
  ComparisonRow r;
  r.id = s.Int(0);
  r.created_at_ms = s.Int(1);
  r.label = s.Text(2);
  r.spec_json = s.Text(3);
  return r;
}

}  // namespace

std::optional<ComparisonRow> Database::GetComparison(int64_t id) {
  Transaction tx(conn_, Transaction::kRead);
  std::optional<ComparisonRow> row;
  {
    auto q = conn_.Prepare("SELECT id, created_at, label, spec_json FROM comparisons WHERE id = ?");
    q->Bind(1, id);
    if (!q->Step()) return std::nullopt;
    row = ReadComparison(*q);
  }
  row->run_ids = ComparisonRunIds(conn_, id);
  tx.Commit();
  return row;
}

Page<ComparisonRow> Database::ListComparisons(int limit, const std::string& cursor) {
  if (limit < 1 || limit > kMaxPageSize) throw FieldError("limit", "must be in [1, " + std::to_string(kMaxPageSize) + "]");
  const int64_t before = cursor.empty() ? INT64_MAX : DecodeCursor(cursor, "-id").id;
  Transaction tx(conn_, Transaction::kRead);
  Page<ComparisonRow> page;
  bool more = false;
  {
    auto q = conn_.Prepare(
        "SELECT id, created_at, label, spec_json FROM comparisons WHERE id < ? ORDER BY id DESC LIMIT ?");
    q->Bind(1, before);
    q->Bind(2, static_cast<int64_t>(limit) + 1);
    while (q->Step()) {
      if (static_cast<int>(page.items.size()) == limit) {
        more = true;
        break;
      }
      page.items.push_back(ReadComparison(*q));
    }
  }
  for (ComparisonRow& r : page.items) r.run_ids = ComparisonRunIds(conn_, r.id);
  tx.Commit();
  if (more) page.next_cursor = EncodeCursor("-id", static_cast<double>(page.items.back().id), page.items.back().id);
  return page;
}


}  // namespace db
