#pragma once
/// The run's time series in structure-of-arrays form: one contiguous vector per
/// channel, sized before the step loop so recording never allocates.
#include <array>
#include <string_view>
#include <vector>

namespace vt {

/// Every recorded channel (the plots and metrics read these). Vector quantities are per axis 1..3.
enum Channel : int {
  kT,
  kX, kY, kPsi,              // eta
  kXd, kYd, kPsid,           // eta_d (true reference)
  kXf, kYf, kPsif,           // eta_d* (the controller's filtered reference)
  kU, kV, kR,                // nu
  kUc, kVc, kRc,             // nu* (velocity command)
  kTauO1, kTauO2, kTauO3,    // tau_o (commanded)
  kTau1, kTau2, kTau3,       // tau (applied)
  kD1, kD2, kD3,             // true disturbance M^-1 b (acceleration)
  kDhat1, kDhat2, kDhat3,    // its estimate
  kXi1, kXi2, kXi3,          // true unmodeled dynamics theta F1 (acceleration)
  kXihat1, kXihat2, kXihat3, // its estimate
  kZeta1, kZeta2, kZeta3,    // auxiliary system state
  kPhiHat,                   // NN weight-norm estimate
  kOmegaHat1, kOmegaHat2, kOmegaHat3,  // robust gain
  kChannelCount
};

/// Names as used by the API, CSV headers and storage ("t", "x", "tau1", ...).
const std::array<std::string_view, kChannelCount>& ChannelNames();

struct Record {
  std::vector<std::vector<double>> channels;  ///< [channel][sample]
  size_t samples{0};

  void Allocate(size_t n);
  const std::vector<double>& operator[](Channel c) const { return channels[c]; }
};

}  // namespace vt
