#pragma once
/// Reading stored series channels (one BLOB of little-endian float64 per
/// channel row of run_series): used by the whole-series reads of
/// run_store.cpp and by SeriesStream. Internal to the db library.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "series_codec.h"
#include "sqlite.h"

namespace db {

struct ChannelRef {
  int64_t rowid;
  std::string name;
  int64_t samples;
  int encoding{0};  // SeriesEncoding of the row
};

/// The run's channel rows in stored order (empty for a run without series).
std::vector<ChannelRef> ChannelRefs(Connection& c, int64_t run_id);

/// The channels asked for, in that order (all when none are named); an unknown
/// name is FieldError("channels").
std::vector<ChannelRef> SelectChannels(const std::vector<ChannelRef>& all, const std::vector<std::string>& names);

/// Incremental blob I/O over a run's channel rows: one handle moved from row
/// to row. A raw row is read straight into the caller's memory (one copy,
/// where sqlite3_column_blob plus memcpy would make two); a compressed row
/// through a ChannelDecoder holding one block.
class ChannelReader {
 public:
  explicit ChannelReader(Connection& c) : c_(c) {}
  ~ChannelReader();
  ChannelReader(const ChannelReader&) = delete;
  ChannelReader& operator=(const ChannelReader&) = delete;

  /// Points the handle at `ref`'s row; a blob of the wrong size or a damaged
  /// compressed header is SQLITE_CORRUPT.
  void Open(const ChannelRef& ref);
  /// Samples [first, first + out.size()) of the open channel.
  void Read(size_t first, std::span<double> out);

 private:
  Connection& c_;
  sqlite3_blob* blob_{nullptr};
  std::unique_ptr<ChannelDecoder> decoder_;  // for a compressed row; null for a raw one
};

}  // namespace db
