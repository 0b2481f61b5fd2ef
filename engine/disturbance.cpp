#include "disturbance.h"

#include <algorithm>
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

namespace vt {

DisturbanceGenerator::DisturbanceGenerator(const DisturbanceSpec& spec, double h) {
  for (int i = 0; i < 3; ++i) {
    constant_(i) = spec.axes[i].constant;
    for (const Harmonic& hm : spec.axes[i].harmonics) {
      auto it = std::find_if(frequencies_.begin(), frequencies_.end(),
                             [&](const Frequency& f) { return f.omega == hm.omega; });
      if (it == frequencies_.end()) {
        Frequency f{hm.omega, std::cos(0.5 * hm.omega * h), std::sin(0.5 * hm.omega * h), std::cos(hm.omega * h),
                    std::sin(hm.omega * h)};
        frequencies_.push_back(f);
        it = frequencies_.end() - 1;
      }
      it->sin_amp(i) += hm.sin_amp;
      it->cos_amp(i) += hm.cos_amp;
    }
  }
}

StageDisturbance DisturbanceGenerator::Stages(double t) const {
  StageDisturbance b{constant_, constant_, constant_};
  for (const Frequency& f : frequencies_) {
    const double s = std::sin(f.omega * t), c = std::cos(f.omega * t);
    const double s_mid = s * f.cos_half + c * f.sin_half, c_mid = c * f.cos_half - s * f.sin_half;
    const double s_end = s * f.cos_full + c * f.sin_full, c_end = c * f.cos_full - s * f.sin_full;
    b.start += s * f.sin_amp + c * f.cos_amp;
    b.mid += s_mid * f.sin_amp + c_mid * f.cos_amp;
    b.end += s_end * f.sin_amp + c_end * f.cos_amp;
  }
  return b;
}

}  // namespace vt
