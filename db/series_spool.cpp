#include "series_spool.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "errors.h"
#include "series_codec.h"

namespace db {
namespace {

[[noreturn]] void IoError(const char* what) {
  const int e = errno;
  throw Error(e == ENOSPC || e == EDQUOT ? SQLITE_FULL : SQLITE_IOERR,
              std::string("series spill file: ") + what + ": " + std::strerror(e));
}

// An anonymous file in `directory`: O_TMPFILE where the file system has it,
// else a named one unlinked at once.
int OpenSpillFile(const std::string& directory) {
  const std::string dir = directory.empty() ? "." : directory;
#ifdef O_TMPFILE
  const int fd = open(dir.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
  if (fd >= 0) return fd;
#endif
  std::string name = dir + "/.vesseltune-spool-XXXXXX";
  const int named = mkostemp(name.data(), O_CLOEXEC);
  if (named < 0) IoError("create");
  unlink(name.c_str());
  return named;
}

// All n bytes through pwrite or pread: a short transfer continues, EINTR retries.
template <typename Byte, typename Io>
void Whole(Io io, const char* what, int fd, Byte* data, size_t n, uint64_t offset) {
  while (n > 0) {
    const ssize_t done = io(fd, data, n, static_cast<off_t>(offset));
    if (done < 0 && errno == EINTR) continue;
    if (done <= 0) IoError(what);
    data += done;
    n -= static_cast<size_t>(done);
    offset += static_cast<uint64_t>(done);
  }
}

void WriteAll(int fd, const uint8_t* data, size_t n, uint64_t offset) { Whole(pwrite, "write", fd, data, n, offset); }
void ReadAll(int fd, uint8_t* data, size_t n, uint64_t offset) { Whole(pread, "read", fd, data, n, offset); }

void WriteToBlob(sqlite3_blob* blob, const std::vector<uint8_t>& bytes, size_t offset) {
  const int rc = sqlite3_blob_write(blob, bytes.data(), static_cast<int>(bytes.size()), static_cast<int>(offset));
  if (rc != SQLITE_OK) throw Error(rc, std::string("write series: ") + sqlite3_errstr(rc));
}

}  // namespace

SeriesSpool::SeriesSpool(std::vector<std::string> names, SeriesEncoding encoding, const std::string& directory)
    : names_(std::move(names)), blocks_(names_.size()) {
  if (encoding == SeriesEncoding::kRawFloat64) throw Error(SQLITE_MISUSE, "a spooled series is compressed");
  for (const std::string& name : names_) encodings_.push_back(ChannelEncoding(name, encoding));
  fd_ = OpenSpillFile(directory);
}

SeriesSpool::~SeriesSpool() { close(fd_); }

void SeriesSpool::Append(std::span<const std::span<const double>> channels) {
  if (channels.size() != names_.size()) throw Error(SQLITE_MISUSE, "a spooled block of another channel count");
  const size_t n = channels.empty() ? 0 : channels[0].size();
  if (n == 0) return;
  if (ended_ || n > kBlockSamples) throw Error(SQLITE_MISUSE, "a spooled block after the last or too long");
  for (size_t c = 0; c < channels.size(); ++c) {
    if (channels[c].size() != n) throw Error(SQLITE_MISUSE, "spooled channels of different lengths");
    scratch_.clear();
    const size_t size = AppendBlock(channels[c], encodings_[c], scratch_);
    WriteAll(fd_, scratch_.data(), size, spilled_);
    blocks_[c].push_back({spilled_, static_cast<uint32_t>(size)});
    spilled_ += size;
  }
  samples_ += n;
  ended_ = n < kBlockSamples;
}

size_t SeriesSpool::blob_bytes(size_t channel) const {
  size_t n = ChannelHeader(0, encodings_[channel], {}).size() + 4 * blocks_[channel].size();
  for (const Block& b : blocks_[channel]) n += b.size;
  return n;
}

void SeriesSpool::WriteBlob(size_t channel, sqlite3_blob* blob) const {
  std::vector<uint32_t> sizes;
  for (const Block& b : blocks_[channel]) sizes.push_back(b.size);
  std::vector<uint8_t> bytes = ChannelHeader(samples_, encodings_[channel], sizes);
  WriteToBlob(blob, bytes, 0);
  size_t at = bytes.size();
  for (const Block& b : blocks_[channel]) {
    bytes.resize(b.size);
    ReadAll(fd_, bytes.data(), b.size, b.offset);
    WriteToBlob(blob, bytes, at);
    at += b.size;
  }
}

}  // namespace db
