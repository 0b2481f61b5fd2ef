#include "server/study/paper_variants.h"

#include <numbers>

#include "engine/config_error.h"

namespace vt {
namespace {

// The paper's reference starts at (0, 0, 0): the study's set-up starts the vessel 0.5 m
// off in x and y and 30 deg off in heading; "heading on the reference" keeps
// the offset in position only.
const Vec3 kHeadingOnReference{0.5, 0.5, 0.0};

StudyOverrides HeadingOnReference(std::map<std::string, double> tlc = {}) {
  StudyOverrides o;
  o.eta0 = kHeadingOnReference;
  o.tlc = std::move(tlc);
  return o;
}

// omega_1 = 0.5 rad/s in x and y with omega_2 = 4 omega_1 (section V.A's rule
// with the project's ratio); psi keeps the defaults.
std::map<std::string, double> HalfBandwidthXy() {
  return {{"omega_11", 0.5}, {"omega_12", 0.5}, {"omega_21", 2.0}, {"omega_22", 2.0}};
}

std::map<std::string, double> With(std::map<std::string, double> m, const std::string &key, double value) {
  m[key] = value;
  return m;
}

std::string Vec3Text(const Vec3 &v) {
  return "(" + FormatNumber(v(0)) + ", " + FormatNumber(v(1)) + ", " + FormatNumber(v(2)) + ")";
}

}  // namespace

std::vector<std::string> StudyOverrides::Describe() const {
  std::vector<std::string> out;
  if (eta0) out.push_back("eta0 = " + Vec3Text(*eta0));
  if (h) out.push_back("h = " + FormatNumber(*h) + " s");
  if (tau_limit) out.push_back("|tau| <= " + FormatNumber(*tau_limit));
  if (theta) out.push_back("theta = " + FormatNumber(*theta) + " I");
  if (disturbance_scale) out.push_back("b(t) x " + FormatNumber(*disturbance_scale));
  for (const auto &[key, value] : tlc) out.push_back("tlc." + key + " = " + FormatNumber(value));
  return out;
}

void StudyOverrides::Apply(StudyJob &job) const {
  Scenario &s = job.scenario;
  if (eta0) s.eta0 = *eta0;
  if (h) s.h = *h;
  if (tau_limit) {
    s.tau_max = Vec3::Constant(*tau_limit);
    s.tau_min = -s.tau_max;
  }
  if (theta) s.theta = Vec3::Constant(*theta);
  if (disturbance_scale) {
    for (AxisSignal &axis : s.disturbance.axes) {
      axis.constant *= *disturbance_scale;
      for (Harmonic &harmonic : axis.harmonics) {
        harmonic.sin_amp *= *disturbance_scale;
        harmonic.cos_amp *= *disturbance_scale;
      }
    }
  }
  if (job.config.name == "tlc") {
    for (const auto &[key, value] : tlc) job.config.params.emplace(key, value);
  }
}

const Axis3 &PaperVariant::Itae(const Metrics &m) const {
  return itae == ItaeConvention::kAgainstFiltered ? m.itae_vs_filtered : m.itae;
}

std::string PaperVariant::Convention() const {
  std::string out = itae == ItaeConvention::kAgainstFiltered ? "ITAE against eta_d* (the loop's error E1)"
                                                             : "ITAE against eta_d (eq. (65) as printed)";
  const std::vector<std::string> items = overrides.Describe();
  if (items.empty()) out += "; the built-in paper cases' set-up";
  for (const std::string &item : items) out += "; " + item;
  return out;
}

const std::vector<PaperVariant> &PaperVariants() {
  using enum ItaeConvention;
  // The NTD's linear zone needs r1 > |eta_d_dot| / h1 = 0.05 / h1: r1 scales
  // with 1 / h1.
  static const std::vector<PaperVariant> variants = {
      {"faithful",
       "the built-in paper cases (stand-ins for the paper's missing tables), ITAE against the true reference eta_d (eq. (65) "
       "as printed)",
       {},
       kAgainstReference},
      {"loop-error",
       "ITAE of the loop's own error E1 = eta - eta_d* (the error Fig. 3 feeds "
       "back)",
       {},
       kAgainstFiltered},
      {"heading-on-reference", "the vessel starts 0.5 m off in x and y but on the reference heading",
       HeadingOnReference(), kAgainstReference},
      {"loop-error-heading-on-reference", "loop-error with the heading starting on the reference", HeadingOnReference(),
       kAgainstFiltered},
      {"start-on-reference",
       "loop-error with the vessel starting exactly on the reference (eta0 = "
       "0)",
       {.eta0 = Vec3::Zero()},
       kAgainstFiltered},
      {"h-1ms",
       "eq. (65) against eta_d with a 10 x finer sample (h = h1 = 1 ms), "
       "heading on the reference",
       {.eta0 = kHeadingOnReference, .h = 1e-3, .tlc = {{"h1", 1e-3}, {"r1", 200.0}}},
       kAgainstReference},
      {"h-0.1ms",
       "eq. (65) against eta_d with a 100 x finer sample (h = h1 = 0.1 ms), "
       "heading on the reference",
       {.eta0 = kHeadingOnReference, .h = 1e-4, .tlc = {{"h1", 1e-4}, {"r1", 2000.0}}},
       kAgainstReference},
      {"ntd-h1-1ms",
       "eq. (65) against eta_d, the NTD sub-stepped at h1 = 1 ms, heading on "
       "the reference",
       HeadingOnReference({{"h1", 1e-3}, {"r1", 500.0}}), kAgainstReference},
      {"loop-bw-0.5",
       "loop-error-heading-on-reference with omega_1 = 0.5, omega_2 = 2 rad/s "
       "in x and y",
       HeadingOnReference(HalfBandwidthXy()), kAgainstFiltered},
      {"loop-bw-0.5-tau-20",
       "loop-bw-0.5 with twice the actuator margin (|tau| <= 20)",
       {.eta0 = kHeadingOnReference, .tau_limit = 20.0, .tlc = HalfBandwidthXy()},
       kAgainstFiltered},
      {"loop-bw-0.5-beta1-10", "loop-bw-0.5 with a faster ESO (beta1 = 10 1/s)",
       HeadingOnReference(With(HalfBandwidthXy(), "beta1", 10.0)), kAgainstFiltered},
      {"h-0.1ms-bw-0.5-beta1-10",
       "loop-bw-0.5-beta1-10's set-up, eq. (65) against eta_d at h = h1 = 0.1 "
       "ms",
       {.eta0 = kHeadingOnReference,
        .h = 1e-4,
        .tlc = With(With(With(HalfBandwidthXy(), "beta1", 10.0), "h1", 1e-4), "r1", 2000.0)},
       kAgainstReference},
  };
  return variants;
}

const std::string &BestFittingVariant() {
  static const std::string name = "loop-bw-0.5-beta1-10";
  return name;
}

const PaperVariant &FindPaperVariant(const std::string &name) {
  std::string known;
  for (const PaperVariant &v : PaperVariants()) {
    if (v.name == name) return v;
    known += (known.empty() ? "" : ", ") + v.name;
  }
  throw ConfigError("--variant", "unknown variant '" + name + "' (known: " + known + "; or list)");
}

std::string PaperVariantList() {
  std::string out;
  for (const PaperVariant &v : PaperVariants()) {
    out += v.name + (v.name == BestFittingVariant() ? "  (best fit)" : "") + "\n    " + v.summary + "\n    " +
           v.Convention() + "\n";
  }
  return out;
}

}  // namespace vt
