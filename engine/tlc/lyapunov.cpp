#include "lyapunov.h"

#include <stdexcept>

namespace vt::tlc {

Mat6 SolveLyapunov(const Mat6& a, const Mat6& q) {
  using Mat36 = Eigen::Matrix<double, 36, 36>;
  using Vec36 = Eigen::Matrix<double, 36, 1>;
  const Mat6 at = a.transpose();
  Mat36 k = Mat36::Zero();
  // Column-major vec: vec(A^T P) = (I (x) A^T) vec(P), vec(P A) = (A^T (x) I) vec(P).
  for (int blk = 0; blk < 6; ++blk) k.block<6, 6>(6 * blk, 6 * blk) += at;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) k.block<6, 6>(6 * i, 6 * j) += at(i, j) * Mat6::Identity();
  }
  const Eigen::FullPivLU<Mat36> lu(k);
  if (!lu.isInvertible()) throw std::invalid_argument("Lyapunov equation is singular (A not Hurwitz)");
  const Vec36 p = lu.solve(Vec36(-Eigen::Map<const Vec36>(q.data())));
  const Mat6 pm = Eigen::Map<const Mat6>(p.data());
  return 0.5 * (pm + pm.transpose());
}

}  // namespace vt::tlc
