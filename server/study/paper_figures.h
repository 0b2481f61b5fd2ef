#pragma once
/// The time series behind the paper's Figs. 4-13, one CSV per figure with a
/// header row, for anyone to plot:
///   case 1: fig04_trajectory, fig05_tracking, fig06_control, fig07_disturbance_error,
///           fig08_unmodeled_error
///   case 2: fig09 ... fig13, the same five
/// Columns: t, the reference or true signal, then one group per controller
/// suffixed "_<controller>" (e.g. x_tlc, tau1_pid). Estimation-error figures
/// hold true - estimate only for controllers that estimate (their estimate
/// channels are not identically zero); the baselines estimate nothing.
#include <string>
#include <vector>

#include "server/study/study_runner.h"

namespace vt {

/// `runs` holds recorded runs of paper-case1 and paper-case2 (any controllers).
/// Creates `dir`; returns the paths written. ConfigError(field) when it cannot write.
std::vector<std::string> WritePaperFigures(const std::string& dir, const std::vector<StudyRun>& runs,
                                           const std::string& field);

}  // namespace vt
