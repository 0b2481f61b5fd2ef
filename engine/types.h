#pragma once
/// Fixed-size linear algebra types used throughout the engine. Fixed sizes keep
/// the step loop free of heap allocation.
#include <Eigen/Dense>
#include <array>

namespace vt {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
/// One number per axis (x, y, psi or surge, sway, yaw), for metrics.
using Axis3 = std::array<double, 3>;

}  // namespace vt
