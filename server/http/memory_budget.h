#pragma once
/// The server-wide memory budget of simulations (`serve --max-memory`): each
/// simulation is admitted by its predicted size (its record, or the chunk it
/// streams through, plus a fixed allowance) before it runs, and holds that
/// much until its response is built. When the simulations in progress and a
/// new one would exceed the budget, the new one is answered 503 `unavailable`
/// with the figures, rather than the process growing until the kernel or the
/// container's limit kills it.
#include <atomic>
#include <cstddef>
#include <string>

namespace vt {

/// "1048576", "512K", "512M", "2G", "1T" (K = 1024); ConfigError(field) otherwise.
size_t ParseByteSize(const std::string& text, const std::string& field);

/// The default budget: half the cgroup's memory limit
/// (/sys/fs/cgroup/memory.max) when one is set, else half the machine's RAM.
/// `source` says which.
size_t DefaultMemoryBudget(std::string* source = nullptr);

/// "512 MiB", "1.5 GiB": a size in a message.
std::string FormatBytes(size_t bytes);

class MemoryBudget {
 public:
  explicit MemoryBudget(size_t limit) : limit_(limit) {}

  /// Held while a simulation runs; releases its bytes when destroyed.
  class Lease {
   public:
    Lease(MemoryBudget* budget, size_t bytes) : budget_(budget), bytes_(bytes) {}
    ~Lease() {
      if (budget_ != nullptr) budget_->in_use_.fetch_sub(bytes_);
    }
    Lease(Lease&& o) noexcept : budget_(o.budget_), bytes_(o.bytes_) { o.budget_ = nullptr; }
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    Lease& operator=(Lease&&) = delete;

   private:
    MemoryBudget* budget_;
    size_t bytes_;
  };

  /// Reserves `bytes` for `what` ("this run", "this comparison"), or throws
  /// ApiError(kUnavailable) saying how much it needs and how much is free.
  Lease Admit(size_t bytes, const std::string& what);

  size_t limit() const { return limit_; }
  size_t in_use() const { return in_use_.load(); }

 private:
  const size_t limit_;
  std::atomic<size_t> in_use_{0};
};

}  // namespace vt
