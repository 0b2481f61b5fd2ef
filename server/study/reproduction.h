#pragma once
/// The paper's comparison study (`vesseltune reproduce`): paper-case1 and
/// paper-case2 with the proposed scheme and its three baselines at their
/// defaults, our ITAE beside Tables 3 and 4, and our proposed/baseline ratios
/// beside the paper's percentages.
#include <string>
#include <vector>

#include "server/codec/json_io.h"
#include "server/study/paper_variants.h"
#include "server/study/study_runner.h"

namespace vt {

/// Every PaperCases() scenario with every StudyControllers() controller, case-major.
std::vector<StudyJob> ReproductionJobs();

/// tlc's ITAE under the variant's convention over the paper's, per axis:
/// the range of the six ratios, the furthest axis and the share of the
/// reference filter's lag in tlc's ITAE against eta_d, as one line.
std::string ConventionNote(const std::vector<StudyRun>& runs, const PaperVariant& variant);

/// {"variant": name, "variant_summary", "convention": what the paper columns are compared with,
///  "convention_note": ConventionNote,
///  "cases": {"paper-case1": {"table": "Table 3",
///     "controllers": {"tlc": {"itae": [x, y, psi] (against eta_d), "itae_sum", "itae_vs_filtered",
///                             "itae_compared": the variant's ITAE,
///                             "percent": [..] (100 itae_compared_tlc / itae_compared_this; baselines only),
///                             "params", "metrics"}, ...},
///     "ratio_to_paper": {"tlc": [..] (itae_compared / the paper's), ...},
///     "paper": {"itae": {"tlc": [..], ...}, "percent": {"backstepping": [..], ...}}}, ...},
///  "controllers": ["tlc", "backstepping", "adsmc", "pid"]}
json ReproductionToJson(const std::vector<StudyRun>& runs, const PaperVariant& variant = PaperVariants().front());

/// The printed tables: the convention, per case ITAE ours | paper (the
/// variant's ITAE) with the ratio ours / paper, tlc/baseline % ours | paper,
/// and ITAE against the filtered reference eta_d*.
std::string ReproductionTable(const std::vector<StudyRun>& runs,
                              const PaperVariant& variant = PaperVariants().front());

}  // namespace vt
