#pragma once
/// The paper's comparison study (`vesseltune reproduce`): paper-case1 and
/// paper-case2 with the proposed scheme and its three baselines at their
/// defaults, our ITAE beside Tables 3 and 4, and our proposed/baseline ratios
/// beside the paper's percentages.
#include <string>
#include <vector>

#include "server/codec/json_io.h"
#include "server/study/study_runner.h"

namespace vt {

/// Every PaperCases() scenario with every StudyControllers() controller, case-major.
std::vector<StudyJob> ReproductionJobs();

/// {"cases": {"paper-case1": {"table": "Table 3",
///     "controllers": {"tlc": {"itae": [x, y, psi], "itae_sum", "itae_vs_filtered",
///                             "percent": [..] (100 ITAE_tlc / ITAE_this; baselines only),
///                             "params", "metrics"}, ...},
///     "paper": {"itae": {"tlc": [..], ...}, "percent": {"backstepping": [..], ...}}}, ...},
///  "controllers": ["tlc", "backstepping", "adsmc", "pid"]}
json ReproductionToJson(const std::vector<StudyRun>& runs);

/// The printed tables: per case ITAE ours | paper, tlc/baseline % ours | paper,
/// and ITAE against the filtered reference eta_d*.
std::string ReproductionTable(const std::vector<StudyRun>& runs);

}  // namespace vt
