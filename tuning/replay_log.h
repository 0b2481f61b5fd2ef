#pragma once
/// Resume by replay. The stored evaluations of an interrupted job are handed
/// in; the job reruns with the same seed and, while the optimiser asks for
/// exactly the stored points in order, is answered from the store without
/// simulating. So the resumed job follows the same path as an uninterrupted
/// one, each evaluation is counted once, and nothing is stored twice. When a
/// request differs (other code version), the replay is abandoned: the job
/// counts what is left of it and restarts from the best stored point.
#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

#include "evaluation.h"

namespace vt {

class ReplayLog {
 public:
  explicit ReplayLog(const std::vector<EvaluationRecord>& stored) : stored_(stored) {}

  /// The stored record `ahead` places past the next one, or null past the end.
  const EvaluationRecord* Peek(size_t ahead = 0) const {
    return next_ + ahead < stored_.size() ? &stored_[next_ + ahead] : nullptr;
  }
  /// The next record was replayed.
  void Advance() { ++next_; }
  /// How many stored records are still to be replayed.
  size_t pending() const { return stored_.size() - std::min(next_, stored_.size()); }
  /// Ends the replay; returns the records it did not reach.
  std::span<const EvaluationRecord> Abandon() {
    const size_t from = std::min(next_, stored_.size());
    next_ = stored_.size();
    return {stored_.data() + from, stored_.size() - from};
  }

 private:
  const std::vector<EvaluationRecord>& stored_;
  size_t next_{0};
};

}  // namespace vt
