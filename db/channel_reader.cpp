#include "channel_reader.h"

#include <algorithm>
#include <bit>

#include "errors.h"

namespace db {
namespace {

void FromLittleEndian(std::span<double> values) {
  if constexpr (std::endian::native != std::endian::little) {
    for (double& v : values) v = std::bit_cast<double>(__builtin_bswap64(std::bit_cast<uint64_t>(v)));
  }
}

void ReadBlob(void* source, size_t offset, std::span<uint8_t> out) {
  auto* blob = static_cast<sqlite3_blob*>(source);
  const int rc = sqlite3_blob_read(blob, out.data(), static_cast<int>(out.size()), static_cast<int>(offset));
  if (rc != SQLITE_OK) throw Error(rc, std::string("read series: ") + sqlite3_errstr(rc));
}

}  // namespace

std::vector<ChannelRef> ChannelRefs(Connection& c, int64_t run_id) {
  auto q = c.Prepare("SELECT rowid, name, samples, encoding FROM run_series WHERE run_id = ? ORDER BY channel");
  q->Bind(1, run_id);
  std::vector<ChannelRef> refs;
  while (q->Step()) refs.push_back({q->Int(0), q->Text(1), q->Int(2), static_cast<int>(q->Int(3))});
  return refs;
}

std::vector<ChannelRef> SelectChannels(const std::vector<ChannelRef>& all, const std::vector<std::string>& names) {
  if (names.empty()) return all;
  std::vector<ChannelRef> picked;
  for (const std::string& name : names) {
    auto it = std::find_if(all.begin(), all.end(), [&](const ChannelRef& r) { return r.name == name; });
    if (it == all.end()) throw FieldError("channels", "unknown channel '" + name + "'");
    picked.push_back(*it);
  }
  return picked;
}

ChannelReader::~ChannelReader() { sqlite3_blob_close(blob_); }

void ChannelReader::Open(const ChannelRef& ref) {
  const int rc = blob_ ? sqlite3_blob_reopen(blob_, ref.rowid)
                       : sqlite3_blob_open(c_.handle(), "main", "run_series", "data", ref.rowid, 0, &blob_);
  Check(c_.handle(), rc, "read series");
  const int64_t bytes = sqlite3_blob_bytes(blob_);
  decoder_.reset();
  if (ref.encoding != static_cast<int>(SeriesEncoding::kRawFloat64)) {
    // The decoder checks the encoding, the header and the block table against the blob.
    decoder_ = std::make_unique<ChannelDecoder>(ReadBlob, blob_, static_cast<size_t>(bytes), ref.samples,
                                                static_cast<SeriesEncoding>(ref.encoding), ref.name);
    return;
  }
  if (bytes != ref.samples * static_cast<int64_t>(sizeof(double))) {
    throw Error(SQLITE_CORRUPT, "series channel '" + ref.name + "' has " + std::to_string(bytes) + " bytes for " +
                                    std::to_string(ref.samples) + " samples");
  }
}

void ChannelReader::Read(size_t first, std::span<double> out) {
  if (out.empty()) return;
  if (decoder_) {
    decoder_->Read(first, out);
    return;
  }
  Check(c_.handle(),
        sqlite3_blob_read(blob_, out.data(), static_cast<int>(out.size_bytes()), static_cast<int>(first * 8)),
        "read series");
  FromLittleEndian(out);
}

}  // namespace db
