#include "server/http/memory_budget.h"

#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <fstream>

#include "engine/config_error.h"
#include "server/http/errors.h"

namespace vt {

size_t ParseByteSize(const std::string& text, const std::string& field) {
  size_t digits = 0;
  while (digits < text.size() && std::isdigit(static_cast<unsigned char>(text[digits]))) ++digits;
  const std::string suffix = text.substr(digits);
  int shift = -1;
  if (suffix.empty()) shift = 0;
  else if (suffix.size() == 1) {
    switch (std::toupper(static_cast<unsigned char>(suffix[0]))) {
      case 'K': shift = 10; break;
      case 'M': shift = 20; break;
      case 'G': shift = 30; break;
      case 'T': shift = 40; break;
      default: break;
    }
  }
  if (digits == 0 || digits > 15 || shift < 0) {
    throw ConfigError(field, "must be a byte count with an optional K, M, G or T suffix (512M, 2G), got '" + text + "'");
  }
  const unsigned long long n = std::stoull(text.substr(0, digits));
  if (n == 0 || n > (~0ULL >> (shift + 1))) throw ConfigError(field, "must be positive and below 2^63 bytes");
  return static_cast<size_t>(n << shift);
}

size_t DefaultMemoryBudget(std::string* source) {
  std::ifstream cgroup("/sys/fs/cgroup/memory.max");
  std::string limit;
  if (cgroup >> limit && !limit.empty() && limit != "max" &&
      limit.find_first_not_of("0123456789") == std::string::npos) {
    if (source != nullptr) *source = "half the cgroup's memory.max (" + limit + " bytes)";
    return static_cast<size_t>(std::stoull(limit) / 2);
  }
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  const size_t ram = pages > 0 && page > 0 ? static_cast<size_t>(pages) * static_cast<size_t>(page) : size_t{4} << 30;
  if (source != nullptr) *source = "half the machine's RAM (" + FormatBytes(ram) + ")";
  return ram / 2;
}

std::string FormatBytes(size_t bytes) {
  char text[32];
  if (bytes >= (size_t{1} << 30)) std::snprintf(text, sizeof text, "%.1f GiB", static_cast<double>(bytes) / (1 << 30));
  else if (bytes >= (size_t{1} << 20)) std::snprintf(text, sizeof text, "%.1f MiB", static_cast<double>(bytes) / (1 << 20));
  else std::snprintf(text, sizeof text, "%zu KiB", (bytes + 1023) / 1024);
  return text;
}

MemoryBudget::Lease MemoryBudget::Admit(size_t bytes, const std::string& what) {
  size_t used = in_use_.load();
  do {
    if (bytes > limit_ || used > limit_ - bytes) {
      throw ApiError(ErrorCode::kUnavailable,
                     what + " needs " + FormatBytes(bytes) + " of memory and the server's memory budget (--max-memory " +
                         FormatBytes(limit_) + ") has " + FormatBytes(used > limit_ ? 0 : limit_ - used) +
                         " free (" + FormatBytes(used) + " held by simulations in progress)" +
                         (bytes > limit_ ? "; it does not fit even alone: record fewer samples (record_every) or "
                                           "simulate a shorter time"
                                         : "; retry later"));
    }
  } while (!in_use_.compare_exchange_weak(used, used + bytes));
  return Lease(this, bytes);
}

}  // namespace vt
