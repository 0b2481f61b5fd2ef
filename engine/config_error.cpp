#include "config_error.h"

#include <charconv>
#include <cmath>

namespace vt {

std::string FormatNumber(double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "Infinity" : "-Infinity";
  char buf[32];
  auto res = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, res.ptr);
}

void RequireFiniteInRange(const std::string& field, double value, double lo, double hi) {
  if (!std::isfinite(value)) throw ConfigError(field, "must be a finite number, got " + FormatNumber(value));
  if (value < lo || value > hi) {
    throw ConfigError(field, "must be in [" + FormatNumber(lo) + ", " + FormatNumber(hi) + "], got " +
                                 FormatNumber(value));
  }
}

}  // namespace vt
