#pragma once
/// Measurement conventions for the paper's Tables 3 and 4 (`vesseltune
/// reproduce --variant NAME`). The paper's Table 2 (initial state, limits,
/// gains) and the way it evaluated eq. (65) are not in its text; each variant
/// is one named hypothesis: scenario overrides applied to both cases and every
/// controller, tlc parameter overrides, and which ITAE is set beside the
/// paper's (against eta_d, or against the filtered eta_d* the loop tracks).
/// docs/reproduction.md measures every variant against the paper.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/metrics.h"
#include "server/study/study_runner.h"

namespace vt {

/// Which error eq. (65) integrates.
enum class ItaeConvention {
  kAgainstReference,  ///< eta_d - eta (the text of eq. (65))
  kAgainstFiltered,   ///< eta_d* - eta, the loop's own error E1 (= eta_d for
                      ///< controllers without a filter)
};

/// Overrides of a study job: what a variant or a stress scenario changes.
struct StudyOverrides {
  std::optional<Vec3> eta0{};
  std::optional<double> h{};                  ///< controller sample = plant step (s)
  std::optional<double> tau_limit{};          ///< |tau_i| <= limit on every axis (N, N, N m)
  std::optional<double> theta{};              ///< theta_u = theta_v = theta_r
  std::optional<double> disturbance_scale{};  ///< b(t) multiplied by this
  std::map<std::string, double> tlc{};        ///< tlc parameters (other controllers keep their defaults)

  /// The overrides as "key = value" items, for printing and JSON.
  std::vector<std::string> Describe() const;
  /// Applies every override to the job (tlc parameters only to tlc; explicit
  /// user parameters already in job.config win over the variant's).
  void Apply(StudyJob &job) const;
};

struct PaperVariant {
  std::string name;
  std::string summary;  ///< one line: the hypothesis
  StudyOverrides overrides;
  ItaeConvention itae{ItaeConvention::kAgainstReference};

  /// The ITAE of this convention.
  const Axis3 &Itae(const Metrics &m) const;
  /// e.g. "ITAE against eta_d*; eta0 = (0.5, 0.5, 0); omega_11 = 0.5": what the
  /// paper columns are compared with.
  std::string Convention() const;
};

/// Every variant, `faithful` (the study's stand-in set-up, eq. (65) as printed) first.
const std::vector<PaperVariant> &PaperVariants();
/// The variant whose tlc ITAE fits the paper's Tables 3 and 4 best (the tests
/// pin it).
const std::string &BestFittingVariant();
/// Throws ConfigError("--variant", ...) naming the known variants.
const PaperVariant &FindPaperVariant(const std::string &name);
/// `vesseltune reproduce --variant list`: name, summary, convention per
/// variant.
std::string PaperVariantList();

}  // namespace vt
