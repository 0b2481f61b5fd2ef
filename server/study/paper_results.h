#pragma once
/// The paper's published results (Qiu et al., section V.B): the ITAE of
/// Tables 3 and 4 per axis [x, y, psi] and the percentages proposed/baseline
/// its text prints. Data transcribed from the paper, for `reproduce`.
#include <string>
#include <vector>

#include "engine/types.h"

namespace vt {

struct PaperEntry {
  std::string controller;  ///< our name for the paper's controller
  Axis3 itae;
  Axis3 percent;           ///< 100 ITAE_proposed / ITAE_this, as printed (0 for the proposed)
};

struct PaperCase {
  std::string scenario;  ///< "paper-case1", "paper-case2"
  std::string table;     ///< "Table 3", "Table 4"
  std::vector<PaperEntry> entries;  ///< the proposed scheme first

  const PaperEntry* Find(const std::string& controller) const;
};

/// The proposed scheme and its three baselines, in the paper's order.
const std::vector<std::string>& StudyControllers();
const std::vector<PaperCase>& PaperCases();

}  // namespace vt
