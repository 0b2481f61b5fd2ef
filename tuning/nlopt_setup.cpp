#include "nlopt_setup.h"

#include <stdexcept>
#include <string>

namespace vt {

nlopt::algorithm NloptAlgorithm(Algorithm a) {
  switch (a) {
    case Algorithm::kDirectL:
      return nlopt::GN_DIRECT_L;
    case Algorithm::kCrs2Lm:
      return nlopt::GN_CRS2_LM;
    case Algorithm::kIsres:
      return nlopt::GN_ISRES;
    case Algorithm::kEsch:
      return nlopt::GN_ESCH;
    case Algorithm::kBobyqa:
      return nlopt::LN_BOBYQA;
    case Algorithm::kNelderMead:
      return nlopt::LN_NELDERMEAD;
    case Algorithm::kSbplx:
      return nlopt::LN_SBPLX;
    case Algorithm::kCobyla:
      return nlopt::LN_COBYLA;
    default:
      break;
  }
  return nlopt::GN_DIRECT_L;
}

bool NloptConverged(nlopt::result r) {
  return r == nlopt::XTOL_REACHED || r == nlopt::FTOL_REACHED || r == nlopt::SUCCESS || r == nlopt::STOPVAL_REACHED;
}

void ThrowNloptError(const std::exception_ptr& error, Algorithm algorithm) {
  try {
    std::rethrow_exception(error);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("NLopt ") + AlgorithmName(algorithm) + ": " + e.what());
  }
}

NloptSetup::NloptSetup(const SearchSpace& space, NloptStageSettings settings)
    : space_(space), settings_(settings) {
  for (size_t i = 0; i < space.constraints().size(); ++i) constraints_.push_back({&space_, i});
}

nlopt::opt NloptSetup::Make() const {
  const unsigned n = static_cast<unsigned>(space_.size());
  nlopt::opt opt(NloptAlgorithm(settings_.algorithm), n);
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_maxeval(static_cast<int>(settings_.maxeval));
  if (settings_.native_constraints) {
    for (const ConstraintContext& c : constraints_) {
      opt.add_inequality_constraint(&NloptSetup::ConstraintTrampoline, const_cast<ConstraintContext*>(&c), 1e-9);
    }
  }
  if (!IsGlobal(settings_.algorithm)) {
    opt.set_xtol_abs(1e-7);
    opt.set_initial_step(settings_.from_best ? 0.05 : 0.1);
  }
  return opt;
}

double NloptSetup::ConstraintTrampoline(unsigned n, const double* x, double* grad, void* data) {
  (void)n, (void)grad;
  const auto* c = static_cast<const ConstraintContext*>(data);
  // Pure arithmetic on finite inputs; the guard keeps NLopt free of exceptions anyway.
  try {
    return c->space->ConstraintValue(c->index, c->space->ToParams(x));
  } catch (...) {
    return 0.0;
  }
}

}  // namespace vt
