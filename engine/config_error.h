#pragma once
/// The one error type for rejected configuration: it names the offending field
/// (a dotted path such as "params.omega_11" or "h") so every interface can
/// report it the same way (CLI one-liner, HTTP 422 body).
#include <stdexcept>
#include <string>

namespace vt {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string field, const std::string& message)
      : std::runtime_error(field + ": " + message), field_(std::move(field)), message_(message) {}
  const std::string& field() const { return field_; }
  const std::string& message() const { return message_; }

 private:
  std::string field_;
  std::string message_;
};

/// Throws ConfigError(field, ...) unless value is finite and within [lo, hi].
void RequireFiniteInRange(const std::string& field, double value, double lo, double hi);

/// Shortest round-trip text of a number, for error messages.
std::string FormatNumber(double value);

}  // namespace vt
