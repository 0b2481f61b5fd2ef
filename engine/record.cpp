#include "record.h"

#include <algorithm>

namespace vt {
namespace {

constexpr size_t kLineDoubles = 64 / sizeof(double);
constexpr size_t kPageDoubles = 4096 / sizeof(double);

}  // namespace

const std::array<std::string_view, kChannelCount>& ChannelNames() {
  static const std::array<std::string_view, kChannelCount> names = {
      "t",      "x",      "y",      "psi",    "x_d",    "y_d",    "psi_d",  "x_f",     "y_f",
      "psi_f",  "u",      "v",      "r",      "u_c",    "v_c",    "r_c",    "tau_o1",  "tau_o2",
      "tau_o3", "tau1",   "tau2",   "tau3",   "d1",     "d2",     "d3",     "d_hat1",  "d_hat2",
      "d_hat3", "xi1",    "xi2",    "xi3",    "xi_hat1", "xi_hat2", "xi_hat3", "zeta1", "zeta2",
      "zeta3",  "phi_hat", "omega_hat1", "omega_hat2", "omega_hat3"};
  return names;
}

size_t RecordStride(size_t n) {
  if (n < kPageDoubles) return (n + kLineDoubles - 1) / kLineDoubles * kLineDoubles;
  return (n + kPageDoubles - 1) / kPageDoubles * kPageDoubles + kLineDoubles;
}

void Record::Allocate(size_t n) {
  stride_ = RecordStride(n);
  const size_t doubles = stride_ * kChannelCount;
  if (buffer_.capacity() < doubles) buffer_ = PooledBuffer(doubles);
  samples = n;
}

void Record::Truncate(size_t n) { samples = std::min(samples, n); }

Record::Record(const Record& other) : samples(other.samples) {
  if (other.stride_ == 0) return;
  stride_ = other.stride_;
  buffer_ = PooledBuffer(stride_ * kChannelCount);
  for (int c = 0; c < kChannelCount; ++c) {
    const auto from = other[static_cast<Channel>(c)];
    std::copy(from.begin(), from.end(), data(static_cast<Channel>(c)));
  }
}

Record& Record::operator=(const Record& other) {
  if (this != &other) *this = Record(other);
  return *this;
}

}  // namespace vt
