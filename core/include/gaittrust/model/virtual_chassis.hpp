#pragma once
// The virtual chassis (conventions.md section 4): origin at the mean of the body origins, axes the
// principal directions by decreasing variance, x signed toward the head, y signed by the head's x
// axis (single pose) or by continuity (along a curve), z = x cross y.
#include <Eigen/Core>
#include <span>

namespace gaittrust {

struct ChassisFrame {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();   // columns x, y, z
  Eigen::Vector3d variances = Eigen::Vector3d::Zero();  // decreasing
  bool degenerate = false;                              // straight line: y from the head frame
};

// Second variance below this times the first: the points lie on a line.
inline constexpr double kDegenerateVarianceRatio = 1e-12;

// points[0] is the head's origin; head_x is the head frame's x axis (in the same frame as points).
// With previous_axes, y is signed to be continuous with previous_axes' y instead.
ChassisFrame virtual_chassis(std::span<const Eigen::Vector3d> points, const Eigen::Vector3d& head_x,
                             const Eigen::Matrix3d* previous_axes = nullptr);

}  // namespace gaittrust
