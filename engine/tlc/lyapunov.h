#pragma once
/// The continuous Lyapunov equation of Theorem 1, eq. (46), for a constant
/// closed loop (P_dot = 0): A^T P + P A + Q = 0. With constant bandwidths the
/// kinetic A_2c of (32) is constant, so P2 is solved once at Reset and used in
/// Psi1..Psi4 of (38)-(43). Solved through the Kronecker form
///   (I (x) A^T + A^T (x) I) vec(P) = -vec(Q)
/// with a fixed-size 36 x 36 LU (no heap); A must be Hurwitz.
#include "../types.h"

namespace vt::tlc {

/// Throws std::invalid_argument when A has eigenvalues summing to zero
/// (the equation is then singular).
Mat6 SolveLyapunov(const Mat6& a, const Mat6& q);

}  // namespace vt::tlc
