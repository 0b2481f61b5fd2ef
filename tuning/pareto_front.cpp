#include "pareto_front.h"

#include <pagmo/utils/multi_objective.hpp>

namespace vt {

void ParetoFront::Offer(const EvaluationRecord& e) {
  if (objectives_ == 0 || !e.feasible || e.diverged || e.objectives.size() != objectives_) return;
  for (const ParetoPoint& q : front_) {
    if (q.objectives == e.objectives || pagmo::pareto_dominance(q.objectives, e.objectives)) return;
  }
  std::erase_if(front_, [&](const ParetoPoint& q) { return pagmo::pareto_dominance(e.objectives, q.objectives); });
  front_.push_back({e.index, e.params, e.objectives});
}

std::vector<ParetoPoint> ParetoFront::Take(const ParamMap& fixed) {
  for (ParetoPoint& q : front_) {
    for (const auto& [k, v] : fixed) q.params[k] = v;
  }
  return std::move(front_);
}

}  // namespace vt
