#include "disturbance.h"

#include <cmath>
#include <string>

#include "config_error.h"

namespace vt {

DisturbanceSpec NoDisturbance() { return {}; }

DisturbanceSpec PaperDisturbance(double scale) {
  DisturbanceSpec d;
  d.axes[0] = {0.5 * scale, {{0.2, 0.1 * scale, 0.0}, {0.1, 0.0, 0.3 * scale}}};
  d.axes[1] = {0.5 * scale, {{0.2, 0.2 * scale, 0.0}, {0.4, 0.0, 0.2 * scale}}};
  d.axes[2] = {0.5 * scale, {{0.1, 0.1 * scale, 0.0}, {0.2, 0.0, 0.1 * scale}}};
  return d;
}

void ValidateDisturbance(const DisturbanceSpec& d, const std::string& prefix) {
  for (int i = 0; i < 3; ++i) {
    const std::string axis = prefix + ".axes[" + std::to_string(i) + "]";
    RequireFiniteInRange(axis + ".constant", d.axes[i].constant, -1e6, 1e6);
    if (d.axes[i].harmonics.size() > 64) throw ConfigError(axis + ".harmonics", "at most 64 harmonics per axis");
    for (size_t k = 0; k < d.axes[i].harmonics.size(); ++k) {
      const std::string h = axis + ".harmonics[" + std::to_string(k) + "]";
      RequireFiniteInRange(h + ".omega", d.axes[i].harmonics[k].omega, -1e4, 1e4);
      RequireFiniteInRange(h + ".sin_amp", d.axes[i].harmonics[k].sin_amp, -1e6, 1e6);
      RequireFiniteInRange(h + ".cos_amp", d.axes[i].harmonics[k].cos_amp, -1e6, 1e6);
    }
  }
}

Vec3 EvalDisturbance(const DisturbanceSpec& d, double t) {
  Vec3 b;
  for (int i = 0; i < 3; ++i) {
    double sum = d.axes[i].constant;
    for (const Harmonic& h : d.axes[i].harmonics) {
      const double a = h.omega * t;
      if (h.sin_amp != 0.0) sum += h.sin_amp * std::sin(a);
      if (h.cos_amp != 0.0) sum += h.cos_amp * std::cos(a);
    }
    b(i) = sum;
  }
  return b;
}

}  // namespace vt
