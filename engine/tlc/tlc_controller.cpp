#include "tlc_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "../config_error.h"
#include "lyapunov.h"
#include "param_names.h"

namespace vt {
namespace {

// The defaults are the project's own "Table 2" (docs/model.md explains each).
constexpr double kOmega1[3] = {1.0, 1.0, 1.0};  // kinematic bandwidths (rad/s)
constexpr double kOmega2[3] = {4.0, 4.0, 4.0};  // kinetic bandwidths (rad/s), >= 3 x kinematic
constexpr double kXi1 = 1.0;
constexpr double kXi2 = 1.0;
// r1 >= 100 s^-1 x the reference's peak speed and 1000 x its peak acceleration
// (the study's circle, 0.05 m/s and 0.001 m/s^2, keeps r1 = 20).
constexpr double kR1PerSpeed = 100.0;
constexpr double kR1PerAccel = 1000.0;

const char* kAxisKinematic[3] = {"x", "y", "psi"};
const char* kAxisKinetic[3] = {"surge", "sway", "yaw"};

ParamSpec Gain(std::string name, double value, double lo, double hi, std::string unit, std::string doc,
               bool log_scale) {
  return {std::move(name), value, lo, hi, std::move(unit), std::move(doc), true, log_scale};
}
ParamSpec Setting(std::string name, double value, double lo, double hi, std::string unit, std::string doc) {
  return {std::move(name), value, lo, hi, std::move(unit), std::move(doc), false, false};
}
ParamSpec Switch(std::string name, double value, std::string doc) {
  return {std::move(name), value, 0.0, 1.0, "", std::move(doc), false, false};
}

bool FlagOf(const ParamValues& p, const std::string& name) {
  const double v = p.Get(name);
  if (v != 0.0 && v != 1.0) throw ConfigError("params." + name, "must be 0 or 1, got " + FormatNumber(v));
  return v == 1.0;
}

int IntegerOf(const ParamValues& p, const std::string& name) {
  const double v = p.Get(name);
  if (v != std::floor(v)) throw ConfigError("params." + name, "must be an integer, got " + FormatNumber(v));
  return static_cast<int>(v);
}

}  // namespace

ParamSchema TlcController::Schema() { return Schema(StudyGainContext()); }

ParamSchema TlcController::Schema(const GainContext& ctx) {
  // Bandwidths follow the vessel's time scale, force-valued settings its
  // actuators, r1 the reference (bandwidth_rule.h); all exactly the study's
  // values for the study's context.
  const double f = 1.0 / ctx.time_scale;
  const double r1 = std::max({20.0, kR1PerSpeed * ctx.ref_speed, kR1PerAccel * ctx.ref_accel});
  const double force = ctx.force_scale.minCoeff();
  // Psi2 = E^T P2 [0; I] grows with the time scale squared (P2 with 1 / bandwidth,
  // the velocity error E with the Froude speed): the robust boundary layer
  // follows it, the NN's update (quadratic in Psi2) its inverse square, and the
  // robust gain's rate (an acceleration per time per Psi2) its inverse cube.
  const double ts = ctx.time_scale, psi = ts * ts, psi_sq = 1.0 / (psi * psi), psi_rate = 1.0 / (psi * ts);
  ParamSchema s;
  for (int j = 0; j < 3; ++j) {
    const std::string n = std::to_string(j + 1), a = kAxisKinematic[j];
    s.push_back(Gain(tlc::KinematicBandwidth(j), Scaled(kOmega1[j], f), 0.01, 10.0, "rad/s",
                     "kinematic loop bandwidth w_1" + n + " (" + a + "), eq. (24)", true));
  }
  for (int j = 0; j < 3; ++j) {
    const std::string n = std::to_string(j + 1), a = kAxisKinematic[j];
    s.push_back(Gain(tlc::KinematicDamping(j), kXi1, 0.1, 3.0, "", "kinematic loop damping xi_1" + n + " (" + a + "), eq. (24)",
                     false));
  }
  for (int j = 0; j < 3; ++j) {
    const std::string n = std::to_string(j + 1), a = kAxisKinetic[j];
    s.push_back(Gain(tlc::KineticBandwidth(j), Scaled(kOmega2[j], f), 0.03, 50.0, "rad/s",
                     "kinetic loop bandwidth w_2" + n + " (" + a + "), eq. (33); rule: >= 3 " + tlc::KinematicBandwidth(j), true));
  }
  for (int j = 0; j < 3; ++j) {
    const std::string n = std::to_string(j + 1), a = kAxisKinetic[j];
    s.push_back(Gain(tlc::KineticDamping(j), kXi2, 0.1, 3.0, "", "kinetic loop damping xi_2" + n + " (" + a + "), eq. (33)",
                     false));
  }
  s.push_back(Switch("anti_windup", 1,
                     "beyond the paper: 1 = PI integrals hold while saturated (conditional integration)"));
  s.push_back(Switch("damping_rule", 1, "a_j2 of (24)/(33): 1 = 2 xi w (standard), 0 = xi w (as printed)"));
  // Reference filter
  s.push_back(Switch("ntd", 1, "reference filter: 1 = NTD eq. (18), 0 = SOLD eq. (17)"));
  s.push_back(Gain("r1", r1, 0.01, 1e4, "m/s^2", "NTD acceleration factor r1 (bound on |fh|), eq. (18)", true));
  s.push_back(Gain("h1", 0.01, 1e-4, 1.0, "s",
                   "NTD step and fhan filter factor h1; h1 < h sub-steps the NTD (ceil(h/h1) per sample)", true));
  s.push_back(Switch("ntd_closed_form", 1,
                     "h1 < h: 1 = samples inside fhan's linear zone as one closed-form map (equal to sub-stepping "
                     "to rounding), 0 = every sub-step (bit for bit)"));
  s.push_back(Gain("t_m", 0.5, 1e-3, 10.0, "s", "SOLD time constant T_m, eq. (17) (used when ntd = 0)", true));
  s.push_back(Switch("sold_form", 1, "SOLD (17): 1 = critically damped T_m^2 z2' form, 0 = as printed T_m z2'"));
  s.push_back(Switch("ref_bypass", 0, "beyond the paper: 1 = no filter, eta_d and its analytic derivative"));
  s.push_back(Switch("lag_comp", 0, "beyond the paper: 1 = advance the filter output by its measured ramp lag"));
  // Pseudo-differentiator
  s.push_back(Gain("k_pd", Scaled(4.0, f), 0.1, 100.0, "rad/s", "pseudo-differentiator corner k of G(s) = k s/(s+k)", true));
  // ESO
  s.push_back(Switch("eso", 1, "reduced-order ESO (36) and its compensation u_0 on/off"));
  s.push_back(Gain("beta1", Scaled(5.0, f), 0.01, 100.0, "1/s", "ESO gain beta1 (estimate error decays at beta1), eq. (36)",
                   true));
  // MLP neural network
  s.push_back(Switch("nn", 1, "MLP neural network (38)-(39) and its compensation u_n on/off"));
  s.push_back(Gain("gamma1", Scaled(1.0, psi_sq), Scaled(1e-4, psi_sq), 1e4, "", "NN adaptation gain Gamma1, eq. (39)", true));
  s.push_back(Gain("kappa", 0.01, 1e-6, 10.0, "", "NN kappa-correction (leakage), eq. (39)", true));
  s.push_back(Setting("nn_nodes", 5, 1, tlc::MlpNetwork::kMaxNodes, "", "NN hidden nodes l (integer)"));
  s.push_back(Setting("nn_span", 1.0, 0.0, 10.0, "m/s", "NN Gaussian centres spread over [-span, span] per axis"));
  s.push_back(Setting("nn_width", 1.0, 0.01, 100.0, "m/s", "NN Gaussian width b"));
  s.push_back(Setting("q2", 1.0, 1e-3, 1e3, "", "Q2 = q2 I in the Lyapunov equation for P2, eq. (46)"));
  // Robust term
  s.push_back(Switch("robust", 1, "adaptive robust term (40)-(41) and its compensation u_r on/off"));
  s.push_back(Gain("gamma2", Scaled(1.0, psi_rate), Scaled(1e-4, psi_rate), 1e4, "", "robust term adaptation gain Gamma2, eq. (41)", true));
  s.push_back(Gain("gamma", 0.1, 1e-6, 10.0, "", "robust term leakage gamma, eq. (41)", true));
  s.push_back(Setting("robust_eps", Scaled(0.01, psi), 0.0, Scaled(10.0, psi), "", "beyond the paper: tanh(Psi2/eps) boundary layer; 0 = sgn"));
  // Auxiliary system
  s.push_back(Switch("aux", 1, "auxiliary anti-saturation system (42) and u_s on/off"));
  s.push_back(Gain("k_zeta", 1.0, 1e-3, 100.0, "1/s", "auxiliary system decay K_zeta = k_zeta I, eq. (42)", true));
  s.push_back(Gain("k_s", 1.0, 1e-3, 100.0, "", "auxiliary system output gain K_s = k_s I, u_s = K_s zeta (43)",
                   true));
  s.push_back(Gain("sigma", Scaled(0.01, force), 1e-6, Scaled(10.0, force), "N", "auxiliary system ball radius sigma, eq. (42)", true));
  s.push_back(Switch("aux_ball", 1, "inside ||zeta|| < sigma: 1 = zeta' = -K_zeta zeta + dtau, 0 = zeta' = 0 (text)"));
  return s;
}

TlcController::TlcController(const ParamValues& p) {
  const tlc::DampingRule rule =
      FlagOf(p, "damping_rule") ? tlc::DampingRule::kStandard : tlc::DampingRule::kAsPrinted;
  for (int j = 0; j < 3; ++j) {
    kinematic_params_.omega(j) = p.Get(tlc::KinematicBandwidth(j));
    kinematic_params_.xi(j) = p.Get(tlc::KinematicDamping(j));
    kinetic_params_.omega(j) = p.Get(tlc::KineticBandwidth(j));
    kinetic_params_.xi(j) = p.Get(tlc::KineticDamping(j));
  }
  kinematic_params_.rule = rule;
  kinetic_params_.rule = rule;
  kinematic_params_.conditional_integration = kinetic_params_.conditional_integration = FlagOf(p, "anti_windup");

  using Kind = tlc::ReferenceFilter::Kind;
  filter_params_.kind = FlagOf(p, "ref_bypass") ? Kind::kBypass : (FlagOf(p, "ntd") ? Kind::kNtd : Kind::kSold);
  filter_params_.ntd = {p.Get("r1"), p.Get("h1"), FlagOf(p, "ntd_closed_form")};
  filter_params_.sold = {p.Get("t_m"),
                         FlagOf(p, "sold_form") ? tlc::Sold::Form::kCriticallyDamped : tlc::Sold::Form::kAsPrinted};
  filter_params_.lag_compensation = FlagOf(p, "lag_comp");

  pseudo_params_.k = p.Get("k_pd");
  eso_params_.beta1 = p.Get("beta1");
  nn_params_ = {p.Get("gamma1"), p.Get("kappa"), IntegerOf(p, "nn_nodes"), p.Get("nn_span"), p.Get("nn_width")};
  q2_ = p.Get("q2");
  robust_params_ = {p.Get("gamma2"), p.Get("gamma"), p.Get("robust_eps")};
  aux_params_ = {p.Get("k_zeta"), p.Get("k_s"), p.Get("sigma"),
                 FlagOf(p, "aux_ball") ? tlc::AuxiliarySystem::BallMode::kLeave
                                       : tlc::AuxiliarySystem::BallMode::kFrozen};
  on_ = {FlagOf(p, "eso"), FlagOf(p, "nn"), FlagOf(p, "robust"), FlagOf(p, "aux")};
}

void TlcController::Reset(const ControllerContext& ctx) {
  model_ = ctx.model;
  h_ = ctx.h;

  filter_ = tlc::ReferenceFilter(filter_params_);
  filter_.Reset(ctx.ref0, h_);
  kinematic_ = tlc::KinematicLoop(kinematic_params_);
  kinetic_ = tlc::KineticLoop(kinetic_params_, model_);
  pseudo_ = tlc::PseudoDifferentiator(pseudo_params_);
  eso_ = tlc::ReducedEso(eso_params_);
  eso_.Reset(h_, ctx.nu0);
  nn_ = tlc::MlpNetwork(nn_params_);
  nn_.Reset(h_);
  robust_ = tlc::RobustTerm(robust_params_);
  robust_.Reset(h_);
  aux_ = tlc::AuxiliarySystem(aux_params_);
  aux_.Reset();

  // The pseudo-differentiator starts at rest on the first velocity command.
  const tlc::ReferenceFilter::Output f0 = filter_.Current(ctx.ref0);
  pseudo_.Reset(h_, kinematic_.Command(ctx.eta0, f0.eta, f0.eta_dot));
  kinematic_.Reset();
  kinetic_.Reset();

  try {
    p2_ = tlc::SolveLyapunov(kinetic_.spectrum().Desired(), q2_ * Mat6::Identity());
  } catch (const std::invalid_argument& e) {
    throw ConfigError("params.omega_21", e.what());
  }
  internals_ = {};
  telemetry_ = {};
  telemetry_.eta_d_filtered = f0.eta;
}

Vec3 TlcController::Output(const ControllerInput& in) {
  const tlc::ReferenceFilter::Output f = filter_.Current(in.ref);
  const Vec3& nu_c = kinematic_.Command(in.eta, f.eta, f.eta_dot);
  internals_.nu_c_dot = pseudo_.Output(nu_c);
  const Vec3& tau_k = kinetic_.Law(in.nu, nu_c, internals_.nu_c_dot);

  Vec6 e_omega2;
  e_omega2 << kinetic_.telemetry().integral, kinetic_.telemetry().error;
  internals_.psi = (p2_ * e_omega2).tail<3>();  // (E_Omega2^T P2 [0; I])^T, P2 symmetric

  internals_.theta_sq = on_.nn ? nn_.BasisNormSquared(in.nu) : 0.0;
  internals_.v_n = on_.nn ? nn_.Compensation(internals_.psi, internals_.theta_sq) : Vec3::Zero();
  internals_.d_hat = on_.eso ? eso_.Estimate(in.nu) : Vec3::Zero();
  internals_.v_r = on_.robust ? robust_.Output(internals_.psi) : Vec3::Zero();
  internals_.u_s = on_.aux ? aux_.Output() : Vec3::Zero();
  // (43) with u_n = M v_n, u_0 = M d_hat, u_r = M v_r.
  internals_.tau_o = tau_k + internals_.u_s - MassTimes(model_, internals_.v_n + internals_.d_hat + internals_.v_r);

  telemetry_.eta_d_filtered = f.eta;
  telemetry_.nu_command = nu_c;
  telemetry_.disturbance_estimate = internals_.d_hat;
  telemetry_.unmodeled_estimate = internals_.v_n;
  telemetry_.zeta = aux_.zeta();
  telemetry_.phi_hat = nn_.phi_hat();
  telemetry_.omega_hat = robust_.omega_hat();
  return internals_.tau_o;
}

void TlcController::Advance(const ControllerInput& in, const Vec3& tau_applied) {
  const Vec3 dtau = tau_applied - internals_.tau_o;
  filter_.Step(in.ref);
  kinematic_.Advance(h_, (dtau.array() != 0.0).any());
  pseudo_.Advance(kinematic_.telemetry().command);
  kinetic_.Advance(h_, dtau);
  if (on_.eso) {
    const Vec3 phi = NominalDrift(model_, in.nu) + MassSolve(model_, tau_applied) + internals_.v_n;
    eso_.Advance(in.nu, phi);
  }
  if (on_.nn) nn_.Advance(internals_.psi, internals_.theta_sq);
  if (on_.robust) robust_.Advance(internals_.psi);
  if (on_.aux) aux_.Advance(dtau, kinetic_.telemetry().error, h_);
}

}  // namespace vt
