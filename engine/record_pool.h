#pragma once
/// Memory for run records, reused across runs in a process. A full 300 s
/// record is ~10 MB: allocated fresh, every page of it is a first-touch page
/// fault (a full-record run cost 3x a metrics-only one, nearly all of it
/// faults; reusing the memory brings it near 1x). Each thread keeps a few
/// released blocks and hands them out again; a block released on another
/// thread than the one that took it joins that thread's pool.
#include <cstddef>

namespace vt {

/// One page-aligned block of doubles, owned; returned to the pool of the
/// thread that destroys it. Move-only.
class PooledBuffer {
 public:
  PooledBuffer() = default;
  /// At least `doubles` doubles, contents unspecified (a reused block keeps old values).
  explicit PooledBuffer(size_t doubles);
  ~PooledBuffer();
  PooledBuffer(PooledBuffer&& other) noexcept;
  PooledBuffer& operator=(PooledBuffer&& other) noexcept;
  PooledBuffer(const PooledBuffer&) = delete;
  PooledBuffer& operator=(const PooledBuffer&) = delete;

  double* data() const { return data_; }
  size_t capacity() const { return capacity_; }

 private:
  double* data_{nullptr};
  size_t capacity_{0};  ///< in doubles
};

/// What the calling thread's pool holds now (for tests and diagnosis).
struct RecordPoolStats {
  size_t blocks{0};
  size_t bytes{0};
};
RecordPoolStats ThisThreadRecordPool();

/// A thread keeps at most this many released blocks, and at most this many
/// bytes (a 300 s record at h = 0.01 is 9.9 MB): memory held back per thread
/// stays bounded in a server with many threads, and a longer run's block is
/// freed rather than kept.
inline constexpr size_t kRecordPoolBlocks = 2;
inline constexpr size_t kRecordPoolBytes = size_t{32} << 20;

}  // namespace vt
