#pragma once
/// The ablation of tlc's blocks under stress (`vesseltune reproduce
/// --ablation`): at the defaults the ESO absorbs theta F1 and d together and
/// the NN, the robust term and the auxiliary system do no measurable work.
/// Each stress case is a set-up (overrides of a paper case) chosen to give one
/// block work, run with every block on and once with each listed block off;
/// the cost of removing a block is measured on the loop's ITAE against eta_d*
/// (the NTD's lag is the same with and without the block).
#include <string>
#include <vector>

#include "server/codec/json_io.h"
#include "server/study/paper_variants.h"

namespace vt {

struct StressCase {
  std::string name;
  std::string scenario;  ///< paper-case1 or paper-case2
  std::string summary;
  StudyOverrides overrides;          ///< applied to the scenario with tlc
  std::vector<std::string> removed;  ///< tlc switches turned off one at a time
};

const std::vector<StressCase> &StressCases();

/// Per case: the run with every block on, then one per removed block, in order.
std::vector<StudyJob> StressAblationJobs();

/// {"metric": "itae_vs_filtered", "cases": [{"name", "scenario", "summary",
/// "overrides": [..],
///   "rows": [{"removed": "" | "nn", "itae": [..], "itae_sum",
///   "change_percent", "saturated_fraction": [..],
///             "diverged"}, ...]}, ...]}
json StressAblationToJson(const std::vector<StudyRun> &runs);
/// The same as a printed table.
std::string StressAblationTable(const std::vector<StudyRun> &runs);

}  // namespace vt
