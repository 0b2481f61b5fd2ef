#pragma once
/// Random draws that are the same on every machine and standard library.
/// std::mt19937_64's output sequence is fixed by the C++ standard, but the
/// std::*_distribution classes are not (libstdc++ and libc++ turn the same bits
/// into different numbers), so the few distributions needed are written here.
#include <cmath>
#include <cstdint>
#include <random>

namespace vt {

class PortableRandom {
 public:
  explicit PortableRandom(std::uint64_t seed) : engine_(seed) {}
  /// Uniform in [0, 1): the top 53 bits of one 64-bit draw.
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  /// Standard normal by Box-Muller (two draws per value; the second is not
  /// cached so that each value costs a fixed number of draws).
  double Normal() {
    const double u1 = 1.0 - Uniform();  // in (0, 1]: log is finite
    const double u2 = Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace vt
