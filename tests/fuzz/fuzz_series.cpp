// libFuzzer target for the stored-series decoder (db/series_codec.h): a
// compressed channel read back from a file is outside input. The first byte
// picks the encoding and the sample count the row claims, the rest is the
// blob. Decoding must either give exactly that many samples or throw
// db::Error; it must never read or write out of bounds (ASan) or allocate
// beyond one block. Every input is also encoded as float64 samples and
// decoded back, which must be bit-exact.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <span>
#include <vector>

#include "db/errors.h"
#include "db/series_codec.h"

namespace {

struct Memory {
  const uint8_t* data;
  size_t size;
};

void ReadMemory(void* source, size_t offset, std::span<uint8_t> out) {
  const auto* m = static_cast<Memory*>(source);
  if (offset > m->size || out.size() > m->size - offset) throw db::Error(11, "read past the blob");
  if (!out.empty()) std::memcpy(out.data(), m->data + offset, out.size());
}

void DecodeHostile(const uint8_t* data, size_t size) {
  if (size < 5) return;
  const auto encoding = static_cast<db::SeriesEncoding>(data[0] % 3);
  uint32_t claimed;
  std::memcpy(&claimed, data + 1, 4);
  const int64_t samples = claimed % (1 << 20);
  Memory m{data + 5, size - 5};
  std::vector<double> chunk(4096);
  try {
    if (encoding == db::SeriesEncoding::kRawFloat64) {
      (void)db::DecodeChannel({m.data, m.size}, samples, encoding);
      return;
    }
    db::ChannelDecoder decoder(ReadMemory, &m, m.size, samples, encoding, "fuzz");
    if (decoder.samples() != static_cast<size_t>(samples)) std::abort();
    for (size_t at = 0; at < decoder.samples(); at += chunk.size()) {
      const size_t n = std::min(chunk.size(), decoder.samples() - at);
      decoder.Read(at, std::span<double>(chunk.data(), n));
    }
  } catch (const db::Error&) {
    // a damaged blob is refused: that is the expected outcome
  }
}

void RoundTrip(const uint8_t* data, size_t size) {
  std::vector<double> values(size / 8);
  // An empty vector's data() may be null, and memcpy/memcmp take no null even for 0 bytes.
  if (!values.empty()) std::memcpy(values.data(), data, values.size() * 8);
  const std::vector<uint8_t> blob = db::EncodeChannel(values, db::SeriesEncoding::kZstdFloat64);
  const std::vector<double> back =
      db::DecodeChannel(blob, static_cast<int64_t>(values.size()), db::SeriesEncoding::kZstdFloat64);
  if (back.size() != values.size()) std::abort();
  if (!values.empty() && std::memcmp(back.data(), values.data(), values.size() * 8) != 0) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  DecodeHostile(data, size);
  RoundTrip(data, size);
  return 0;
}
