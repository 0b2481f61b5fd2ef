#include "record_pool.h"

#include <cstdlib>
#include <new>
#include <utility>

namespace vt {
namespace {

constexpr size_t kPage = 4096;

struct FreeBlock {
  double* data;
  size_t capacity;
};

/// The released blocks of one thread. The state outlives the pool (a trivially
/// destructible thread_local): a buffer destroyed during thread exit, after
/// the pool, frees its block instead of touching the destroyed pool.
enum class PoolState { kUnused, kAlive, kDestroyed };
thread_local PoolState pool_state = PoolState::kUnused;

struct ThreadPool {
  FreeBlock blocks[kRecordPoolBlocks]{};
  size_t count{0};
  size_t bytes{0};
  ThreadPool() { pool_state = PoolState::kAlive; }
  ~ThreadPool() {
    pool_state = PoolState::kDestroyed;
    for (size_t i = 0; i < count; ++i) std::free(blocks[i].data);
  }
};

ThreadPool& Pool() {
  thread_local ThreadPool pool;
  return pool;
}

double* NewBlock(size_t doubles) {
  const size_t bytes = (doubles * sizeof(double) + kPage - 1) / kPage * kPage;
  void* p = std::aligned_alloc(kPage, bytes == 0 ? kPage : bytes);
  if (p == nullptr) throw std::bad_alloc();
  return static_cast<double*>(p);
}

}  // namespace

PooledBuffer::PooledBuffer(size_t doubles) {
  if (pool_state == PoolState::kDestroyed) {
    data_ = NewBlock(doubles);
    capacity_ = doubles;
    return;
  }
  ThreadPool& pool = Pool();
  // The smallest kept block that is large enough.
  size_t best = pool.count;
  for (size_t i = 0; i < pool.count; ++i) {
    if (pool.blocks[i].capacity >= doubles && (best == pool.count || pool.blocks[i].capacity < pool.blocks[best].capacity)) {
      best = i;
    }
  }
  if (best < pool.count) {
    data_ = pool.blocks[best].data;
    capacity_ = pool.blocks[best].capacity;
    pool.bytes -= capacity_ * sizeof(double);
    pool.blocks[best] = pool.blocks[--pool.count];
    return;
  }
  data_ = NewBlock(doubles);
  capacity_ = doubles;
}

PooledBuffer::~PooledBuffer() {
  if (data_ == nullptr) return;
  const size_t bytes = capacity_ * sizeof(double);
  if (pool_state != PoolState::kDestroyed) {
    ThreadPool& pool = Pool();
    if (pool.count < kRecordPoolBlocks && pool.bytes + bytes <= kRecordPoolBytes) {
      pool.blocks[pool.count++] = {data_, capacity_};
      pool.bytes += bytes;
      return;
    }
  }
  std::free(data_);
}

PooledBuffer::PooledBuffer(PooledBuffer&& other) noexcept
    : data_(std::exchange(other.data_, nullptr)), capacity_(std::exchange(other.capacity_, 0)) {}

PooledBuffer& PooledBuffer::operator=(PooledBuffer&& other) noexcept {
  if (this != &other) {
    PooledBuffer old(std::move(*this));
    data_ = std::exchange(other.data_, nullptr);
    capacity_ = std::exchange(other.capacity_, 0);
  }
  return *this;
}

RecordPoolStats ThisThreadRecordPool() {
  if (pool_state == PoolState::kDestroyed) return {};
  const ThreadPool& pool = Pool();
  return {pool.count, pool.bytes};
}

}  // namespace vt
