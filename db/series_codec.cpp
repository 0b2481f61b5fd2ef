#include "series_codec.h"

#include <sqlite3.h>

#include <algorithm>
#include <bit>
#include <cstring>

#include "errors.h"

namespace db {
namespace {

constexpr size_t kHeaderBytes = 24;
// Level -1 (zstd's fast mode, literals stored as they are): on a 300 s tlc
// record 26 % less compression time than level 1 at the same size (4.998
// against 5.010 MB; level 3: 4.961 MB at 7 % more time). The low byte planes
// are noise that Huffman coding of literals cannot shrink. Any level decodes
// the same way: files written at level 1 read as before.
constexpr int kZstdLevel = -1;
constexpr uint64_t kMaxBlockSamples = uint64_t{1} << 20;

size_t Width(SeriesEncoding e) { return e == SeriesEncoding::kZstdFloat32 ? 4 : 8; }

void PutU32(uint8_t* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<uint8_t>(v >> (8 * i));
}
void PutU64(uint8_t* p, uint64_t v) {
  for (int i = 0; i < 8; ++i) p[i] = static_cast<uint8_t>(v >> (8 * i));
}
uint32_t GetU32(const uint8_t* p) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(p[i]) << (8 * i);
  return v;
}
uint64_t GetU64(const uint8_t* p) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<uint64_t>(p[i]) << (8 * i);
  return v;
}

uint64_t StoredBits(double v, size_t width) {
  return width == 8 ? std::bit_cast<uint64_t>(v) : std::bit_cast<uint32_t>(static_cast<float>(v));
}
double FromBits(uint64_t bits, size_t width) {
  return width == 8 ? std::bit_cast<double>(bits)
                    : static_cast<double>(std::bit_cast<float>(static_cast<uint32_t>(bits)));
}

// One compression context per thread: creating one costs more than a block.
ZSTD_CCtx* ThreadCCtx() {
  struct Holder {
    ZSTD_CCtx* c = ZSTD_createCCtx();
    ~Holder() { ZSTD_freeCCtx(c); }
  };
  thread_local Holder holder;
  return holder.c;
}

// Transposes an 8 x 8 byte matrix held as 8 little-endian words (byte j of
// w[i] becomes byte i of w[j]): 4-byte, then 2-byte, then 1-byte blocks
// swapped across the diagonal. 24 word operations instead of 64 byte moves.
// Its own inverse, so the encoder's shuffle and the decoder's unshuffle.
inline void Transpose8x8(uint64_t w[8]) {
  for (int i = 0; i < 4; ++i) {
    const uint64_t a = w[i], b = w[i + 4];
    w[i] = (a & 0x00000000ffffffffULL) | (b << 32);
    w[i + 4] = (a >> 32) | (b & 0xffffffff00000000ULL);
  }
  for (int i : {0, 1, 4, 5}) {
    const uint64_t a = w[i], b = w[i + 2];
    w[i] = (a & 0x0000ffff0000ffffULL) | ((b & 0x0000ffff0000ffffULL) << 16);
    w[i + 2] = ((a >> 16) & 0x0000ffff0000ffffULL) | (b & 0xffff0000ffff0000ULL);
  }
  for (int i : {0, 2, 4, 6}) {
    const uint64_t a = w[i], b = w[i + 1];
    w[i] = (a & 0x00ff00ff00ff00ffULL) | ((b & 0x00ff00ff00ff00ffULL) << 8);
    w[i + 1] = ((a >> 8) & 0x00ff00ff00ff00ffULL) | (b & 0xff00ff00ff00ff00ULL);
  }
}

constexpr bool kLittleEndian = std::endian::native == std::endian::little;

// The delta + byte-shuffle of one block: planes[j * count + i] is byte j of
// the i-th difference. Float64 on a little-endian host goes 8 values at a
// time through Transpose8x8 (the same bytes as the loop after it).
void ShuffleBlock(const double* values, size_t count, size_t width, uint8_t* planes) {
  uint64_t prev = 0;
  size_t i = 0;
  if (kLittleEndian && width == 8) {
    for (; i + 8 <= count; i += 8) {
      uint64_t w[8];
      for (int k = 0; k < 8; ++k) {
        const uint64_t x = std::bit_cast<uint64_t>(values[i + k]);
        w[k] = x - prev;  // wrapping: exact in both directions
        prev = x;
      }
      Transpose8x8(w);
      for (int j = 0; j < 8; ++j) std::memcpy(planes + j * count + i, &w[j], 8);
    }
  }
  for (; i < count; ++i) {
    const uint64_t x = StoredBits(values[i], width);
    const uint64_t d = x - prev;
    prev = x;
    for (size_t j = 0; j < width; ++j) planes[j * count + i] = static_cast<uint8_t>(d >> (8 * j));
  }
}

// The inverse of ShuffleBlock: the differences summed back into values.
void UnshuffleBlock(const uint8_t* planes, size_t count, size_t width, double* values) {
  uint64_t prev = 0;
  size_t i = 0;
  if (kLittleEndian && width == 8) {
    for (; i + 8 <= count; i += 8) {
      uint64_t w[8];
      for (int j = 0; j < 8; ++j) std::memcpy(&w[j], planes + j * count + i, 8);
      Transpose8x8(w);
      for (int k = 0; k < 8; ++k) {
        prev += w[k];
        values[i + k] = std::bit_cast<double>(prev);
      }
    }
  }
  for (; i < count; ++i) {
    uint64_t d = 0;
    for (size_t j = 0; j < width; ++j) d |= static_cast<uint64_t>(planes[j * count + i]) << (8 * j);
    prev += d;
    if (width == 4) prev &= 0xffffffffu;
    values[i] = FromBits(prev, width);
  }
}

}  // namespace

std::vector<uint8_t> EncodeChannel(std::span<const double> values, SeriesEncoding encoding) {
  if (encoding == SeriesEncoding::kRawFloat64) {
    std::vector<uint8_t> out(values.size() * 8);
    for (size_t i = 0; i < values.size(); ++i) PutU64(&out[i * 8], std::bit_cast<uint64_t>(values[i]));
    return out;
  }
  const size_t n = values.size();
  const size_t blocks = (n + kBlockSamples - 1) / kBlockSamples;
  std::vector<uint32_t> sizes(blocks);
  std::vector<uint8_t> out(kHeaderBytes + 4 * blocks);
  out.reserve(out.size() + n * Width(encoding) / 2);  // about what a record's channels take (2x)
  for (size_t b = 0; b < blocks; ++b) {
    const size_t first = b * kBlockSamples, count = std::min<size_t>(kBlockSamples, n - first);
    sizes[b] = static_cast<uint32_t>(AppendBlock(values.subspan(first, count), encoding, out));
  }
  const std::vector<uint8_t> header = ChannelHeader(n, encoding, sizes);
  std::copy(header.begin(), header.end(), out.begin());
  return out;
}

size_t AppendBlock(std::span<const double> values, SeriesEncoding encoding, std::vector<uint8_t>& out) {
  const size_t width = Width(encoding);
  // Scratch of the thread, reused from call to call: the planes of one block
  // and zstd's output for it (the blob grows by what it wrote, nothing is
  // zero-filled first).
  thread_local std::vector<uint8_t> planes, packed;
  planes.resize(kBlockSamples * width);
  packed.resize(ZSTD_compressBound(planes.size()));
  const size_t count = values.size();
  if (count > kBlockSamples) throw Error(SQLITE_MISUSE, "a series block of more than kBlockSamples samples");
  ShuffleBlock(values.data(), count, width, planes.data());
  const size_t written =
      ZSTD_compressCCtx(ThreadCCtx(), packed.data(), packed.size(), planes.data(), count * width, kZstdLevel);
  if (ZSTD_isError(written)) throw Error(SQLITE_ERROR, std::string("zstd: ") + ZSTD_getErrorName(written));
  out.insert(out.end(), packed.begin(), packed.begin() + static_cast<ptrdiff_t>(written));
  return written;
}

std::vector<uint8_t> ChannelHeader(size_t samples, SeriesEncoding encoding, std::span<const uint32_t> block_sizes) {
  std::vector<uint8_t> out(kHeaderBytes + 4 * block_sizes.size());
  std::memcpy(out.data(), "VTZ1", 4);
  out[4] = static_cast<uint8_t>(Width(encoding));
  PutU64(&out[8], samples);
  PutU32(&out[16], kBlockSamples);
  PutU32(&out[20], static_cast<uint32_t>(block_sizes.size()));
  for (size_t b = 0; b < block_sizes.size(); ++b) PutU32(&out[kHeaderBytes + 4 * b], block_sizes[b]);
  return out;
}

SeriesEncoding ChannelEncoding(std::string_view name, SeriesEncoding series) {
  return series == SeriesEncoding::kZstdFloat32 && name == "t" ? SeriesEncoding::kZstdFloat64 : series;
}

EncodedSeries EncodeSeries(const SeriesView& series, SeriesEncoding encoding) {
  EncodedSeries out;
  for (size_t c = 0; c < series.channels.size(); ++c) {
    const SeriesEncoding e = ChannelEncoding(c < series.names.size() ? series.names[c] : "", encoding);
    out.encodings.push_back(e);
    out.blobs.push_back(EncodeChannel(series.channels[c], e));
  }
  return out;
}

ChannelDecoder::ChannelDecoder(ReadBytes read, void* source, size_t blob_bytes, int64_t samples,
                               SeriesEncoding encoding, std::string name)
    : read_(read), source_(source), name_(std::move(name)), width_(Width(encoding)) {
  if (encoding != SeriesEncoding::kZstdFloat64 && encoding != SeriesEncoding::kZstdFloat32) {
    Corrupt("unknown encoding");
  }
  if (samples < 0) Corrupt("a negative sample count");
  if (blob_bytes < kHeaderBytes) Corrupt("a blob shorter than its header");
  uint8_t header[kHeaderBytes];
  read_(source_, 0, std::span<uint8_t>(header, kHeaderBytes));
  if (std::memcmp(header, "VTZ1", 4) != 0) Corrupt("no VTZ1 header");
  if (header[4] != width_ || header[5] || header[6] || header[7]) Corrupt("a header of another value width");
  const uint64_t n = GetU64(header + 8);
  const uint64_t per_block = GetU32(header + 16);
  const uint64_t blocks = GetU32(header + 20);
  if (n != static_cast<uint64_t>(samples)) Corrupt("a header of " + std::to_string(n) + " samples");
  if (per_block == 0 || per_block > kMaxBlockSamples) Corrupt("a bad block size");
  if (blocks != n / per_block + (n % per_block != 0)) Corrupt("a block count that does not fit its samples");
  if (blocks > (blob_bytes - kHeaderBytes) / 4) Corrupt("a block table longer than the blob");
  samples_ = static_cast<size_t>(n);
  block_samples_ = static_cast<size_t>(per_block);
  std::vector<uint8_t> table(static_cast<size_t>(blocks) * 4);
  read_(source_, kHeaderBytes, table);
  const uint64_t max_block = ZSTD_compressBound(block_samples_ * width_);
  offsets_.resize(static_cast<size_t>(blocks) + 1);
  offsets_[0] = kHeaderBytes + table.size();
  for (size_t b = 0; b < blocks; ++b) {
    const uint64_t size = GetU32(&table[4 * b]);
    if (size > max_block) Corrupt("a block larger than its samples can compress to");
    offsets_[b + 1] = offsets_[b] + size;  // no overflow: each term is bounded, blocks < 2^32
  }
  if (offsets_.back() != blob_bytes) Corrupt("blocks that do not add up to the blob's size");
  // Last: a throw above must not leave a context behind (no destructor runs).
  dctx_ = ZSTD_createDCtx();
  if (!dctx_) throw Error(SQLITE_NOMEM, "zstd: out of memory");
}

ChannelDecoder::~ChannelDecoder() { ZSTD_freeDCtx(dctx_); }

void ChannelDecoder::Corrupt(const std::string& what) const {
  throw Error(SQLITE_CORRUPT, "series channel '" + name_ + "' is damaged: " + what);
}

void ChannelDecoder::Load(size_t b) {
  if (b == loaded_) return;
  loaded_ = SIZE_MAX;
  const size_t first = b * block_samples_, count = std::min(block_samples_, samples_ - first);
  const size_t size = static_cast<size_t>(offsets_[b + 1] - offsets_[b]);
  packed_.resize(size);
  read_(source_, static_cast<size_t>(offsets_[b]), packed_);
  planes_.resize(count * width_);
  const size_t got = ZSTD_decompressDCtx(dctx_, planes_.data(), planes_.size(), packed_.data(), packed_.size());
  if (ZSTD_isError(got)) Corrupt(std::string("zstd: ") + ZSTD_getErrorName(got));
  if (got != planes_.size()) Corrupt("a block of " + std::to_string(got) + " bytes");
  block_.resize(count);
  UnshuffleBlock(planes_.data(), count, width_, block_.data());
  loaded_ = b;
}

void ChannelDecoder::Read(size_t first, std::span<double> out) {
  if (first > samples_ || out.size() > samples_ - first) Corrupt("a read past its samples");
  size_t done = 0;
  while (done < out.size()) {
    const size_t at = first + done, b = at / block_samples_, in = at % block_samples_;
    Load(b);
    const size_t take = std::min(out.size() - done, block_.size() - in);
    std::copy_n(block_.begin() + static_cast<ptrdiff_t>(in), take, out.begin() + static_cast<ptrdiff_t>(done));
    done += take;
  }
}

namespace {
struct Memory {
  std::span<const uint8_t> bytes;
};
void ReadMemory(void* source, size_t offset, std::span<uint8_t> out) {
  const auto& m = *static_cast<Memory*>(source);
  if (offset > m.bytes.size() || out.size() > m.bytes.size() - offset) {
    throw Error(SQLITE_CORRUPT, "series blob read past its end");
  }
  std::copy_n(m.bytes.begin() + static_cast<ptrdiff_t>(offset), out.size(), out.begin());
}
}  // namespace

std::vector<double> DecodeChannel(std::span<const uint8_t> blob, int64_t samples, SeriesEncoding encoding) {
  if (encoding == SeriesEncoding::kRawFloat64) {
    if (samples < 0 || blob.size() / 8 != static_cast<uint64_t>(samples) || blob.size() % 8) {
      throw Error(SQLITE_CORRUPT, "raw series blob of " + std::to_string(blob.size()) + " bytes");
    }
    std::vector<double> out(blob.size() / 8);
    for (size_t i = 0; i < out.size(); ++i) out[i] = std::bit_cast<double>(GetU64(&blob[i * 8]));
    return out;
  }
  Memory m{blob};
  ChannelDecoder decoder(ReadMemory, &m, blob.size(), samples, encoding, "blob");
  std::vector<double> out(decoder.samples());
  decoder.Read(0, out);
  return out;
}

}  // namespace db
