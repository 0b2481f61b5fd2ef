#pragma once
/// A series stored as it is produced, a block at a time: each appended block
/// of every channel is compressed (series_codec.h) and written to a spill
/// file, so a long run holds one block, not its length, until it is stored.
/// InsertRun then writes each channel's blob (header, block table, blocks) in
/// the run's one transaction, a block at a time from the spill file: the
/// stored bytes are those EncodeSeries would give for the whole series.
/// The spill file is unlinked as soon as it is created: nothing of it outlives
/// the process, whatever way the process ends.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "run.h"
#include "sqlite.h"

namespace db {

class SeriesSpool {
 public:
  /// `directory`: where the spill file goes (the database's folder, so that it
  /// is on the disk the run will be stored on, not in a memory-backed /tmp).
  SeriesSpool(std::vector<std::string> names, SeriesEncoding encoding, const std::string& directory);
  ~SeriesSpool();
  SeriesSpool(const SeriesSpool&) = delete;
  SeriesSpool& operator=(const SeriesSpool&) = delete;

  /// The next samples of every channel (one span per name, all the same
  /// length): kBlockSamples, except in the last call.
  void Append(std::span<const std::span<const double>> channels);

  const std::vector<std::string>& names() const { return names_; }
  size_t samples() const { return samples_; }
  SeriesEncoding encoding(size_t channel) const { return encodings_[channel]; }
  /// Stored size of a channel's blob.
  size_t blob_bytes(size_t channel) const;
  /// The compressed blocks spilled so far (about what storing it writes).
  size_t bytes() const { return spilled_; }
  /// Writes channel c's blob into `blob` (opened on a row of blob_bytes(c) bytes).
  void WriteBlob(size_t channel, sqlite3_blob* blob) const;

 private:
  struct Block {
    uint64_t offset;  ///< in the spill file
    uint32_t size;
  };
  std::vector<std::string> names_;
  std::vector<SeriesEncoding> encodings_;
  std::vector<std::vector<Block>> blocks_;  ///< [channel][block]
  size_t samples_{0};
  bool ended_{false};  ///< a block shorter than kBlockSamples came: it was the last
  uint64_t spilled_{0};
  int fd_{-1};
  std::vector<uint8_t> scratch_;  // one compressed block
};

}  // namespace db
