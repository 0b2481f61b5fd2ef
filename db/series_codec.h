#pragma once
/// How one series channel is stored in run_series.data (the row's `encoding`):
/// - kRawFloat64 (0): little-endian IEEE-754 float64, samples * 8 bytes (the
///   only form before schema version 4; such rows are read as they are).
/// - kZstdFloat64 (1): lossless, bit-exact. Blocks of kBlockSamples samples,
///   each on its own: the float64 bit patterns as unsigned integers, each the
///   difference to the previous one (wrapping), the 8 bytes of every value
///   split into 8 planes (byte shuffle: the high bytes of neighbouring samples
///   are mostly equal), then zstd level -1 (rows written at level 1 read the same).
/// - kZstdFloat32 (2): the same over float32 (each value rounded to the nearest
///   float32; lossy, chosen per run).
/// Blob layout (little-endian): "VTZ1", u8 bytes per value (8 or 4), 3 zero
/// bytes, u64 samples, u32 samples per block, u32 blocks, u32 compressed size
/// of each block, then the blocks. Blocks keep reads random-access with one
/// block of memory: a window or a download decodes only the blocks it needs.
///
/// A blob read back from a file is outside input: the decoder checks every
/// size against the blob's length and the row's sample count before it trusts
/// it, and throws Error(SQLITE_CORRUPT) on anything inconsistent.
#include <zstd.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "run.h"

namespace db {

/// Samples per compressed block: 64 KiB of float64, so a reader holds 64 KiB per channel.
inline constexpr uint32_t kBlockSamples = 8192;

/// The stored bytes of a channel (kRawFloat64 included, for tests and tools).
std::vector<uint8_t> EncodeChannel(std::span<const double> values, SeriesEncoding encoding);

/// The pieces of a compressed channel, for a series encoded block by block
/// as it is produced (db/series_spool.h): one block of at most kBlockSamples
/// values appended to `out` (returns its size), and the header with the block
/// table. EncodeChannel is the header followed by every block.
size_t AppendBlock(std::span<const double> values, SeriesEncoding encoding, std::vector<uint8_t>& out);
std::vector<uint8_t> ChannelHeader(size_t samples, SeriesEncoding encoding, std::span<const uint32_t> block_sizes);

/// The encoding channel `name` of a series stored as `series` gets: float32
/// except "t", which stays lossless.
SeriesEncoding ChannelEncoding(std::string_view name, SeriesEncoding series);

/// Every channel of a series encoded as it will be stored: `encoding` for
/// each, except that a kZstdFloat32 series keeps its "t" channel lossless (time
/// stamps stay exact for windows and CSV).
EncodedSeries EncodeSeries(const SeriesView& series, SeriesEncoding encoding);

/// One compressed channel opened for reading: the header checked, the block
/// table read, one decoded block cached. `read(offset, out)` fetches stored
/// bytes (SQLite's incremental blob I/O, or a buffer in tests and the fuzzer).
class ChannelDecoder {
 public:
  using ReadBytes = void (*)(void* source, size_t offset, std::span<uint8_t> out);
  /// `blob_bytes` is the stored size, `samples` the row's sample count (both
  /// checked against the header). Throws Error(SQLITE_CORRUPT, naming `name`).
  ChannelDecoder(ReadBytes read, void* source, size_t blob_bytes, int64_t samples, SeriesEncoding encoding,
                 std::string name);
  ~ChannelDecoder();
  ChannelDecoder(const ChannelDecoder&) = delete;
  ChannelDecoder& operator=(const ChannelDecoder&) = delete;

  size_t samples() const { return samples_; }
  /// Samples [first, first + out.size()); first + out.size() <= samples().
  void Read(size_t first, std::span<double> out);
  /// Points the decoder at another source of the same shape (the blob handle moved).
  void set_source(void* source) { source_ = source; }

 private:
  void Load(size_t block);
  [[noreturn]] void Corrupt(const std::string& what) const;
  ReadBytes read_;
  void* source_;
  std::string name_;
  size_t width_;  // bytes per stored value
  size_t samples_;
  size_t block_samples_;
  std::vector<uint64_t> offsets_;  // blocks + 1 byte offsets into the blob
  std::vector<uint8_t> packed_;    // one compressed block
  std::vector<uint8_t> planes_;    // one decompressed block
  std::vector<double> block_;      // one decoded block
  size_t loaded_{SIZE_MAX};
  ZSTD_DCtx* dctx_{nullptr};
};

/// Decodes a whole blob held in memory (tests and the fuzz target).
std::vector<double> DecodeChannel(std::span<const uint8_t> blob, int64_t samples, SeriesEncoding encoding);

}  // namespace db
