#pragma once
/// A stored series read piece by piece, for responses streamed to a client:
/// the memory held is the caller's buffers, never a whole channel. The reads
/// happen inside one read transaction opened by Open() and ended by the
/// destructor, so every piece comes from the same snapshot even when the run
/// is deleted or the file written meanwhile (WAL keeps the snapshot).
/// The stream reads through SQLite's bounded page cache, with memory-mapped
/// reads off while it lasts: a mapped file counts in the process's resident
/// memory page by page, and a 1 M-step run is 328 MB of file.
/// Uses the Database's connection: keep it on the thread that owns that
/// connection and do nothing else with the connection until it is destroyed.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "channel_reader.h"
#include "database.h"

namespace db {

class SeriesStream {
 public:
  /// nullptr when the run does not exist; FieldError("channels") for a name
  /// the run does not have (all channels when `channels` is empty).
  static std::unique_ptr<SeriesStream> Open(Database& database, int64_t run_id,
                                            const std::vector<std::string>& channels = {});
  ~SeriesStream();
  SeriesStream(const SeriesStream&) = delete;
  SeriesStream& operator=(const SeriesStream&) = delete;

  /// The selected channels, in the order asked for.
  const std::vector<std::string>& names() const { return names_; }
  /// Samples per channel of the stored series.
  size_t samples() const { return samples_; }
  bool has_time() const { return time_ != nullptr; }
  /// Samples [first, first + out.size()) of selected channel c.
  void Read(size_t c, size_t first, std::span<double> out);
  /// The same of the "t" channel; sample indices when the run has none.
  void ReadTime(size_t first, std::span<double> out);
  /// The samples [first, last) whose t lies in [t_from, t_to] (t ascending):
  /// a binary search reading single samples. FieldError("t_from") without "t".
  std::pair<size_t, size_t> Window(const TimeWindow& window);

 private:
  explicit SeriesStream(Connection& c);
  /// PRAGMA mmap_size = 0 for the stream's life, the old size back after its
  /// transaction ended (declared before tx_ so that it is destroyed after it).
  struct MmapOff {
    explicit MmapOff(Connection& c);
    ~MmapOff();
    Connection& c;
    int64_t old_size;
  };
  Connection& conn_;
  MmapOff mmap_off_;
  Transaction tx_;
  std::vector<std::string> names_;
  std::vector<ChannelRef> refs_;
  std::vector<std::unique_ptr<ChannelReader>> readers_;  // one open handle per selected channel
  std::unique_ptr<ChannelReader> time_;
  size_t samples_{0};
};

}  // namespace db
