#pragma once
// Forward kinematics of the untwisted alternating chain (conventions.md section 3). Body 0 is the
// head with the identity frame; joint j turns about x (j even) or y (j odd) by -alpha_j.
#include <Eigen/Core>
#include <span>
#include <vector>

namespace gaittrust {

struct ModuleChain {
  std::vector<Eigen::Matrix3d> rotations;  // R_0 .. R_N (N + 1 bodies)
  std::vector<Eigen::Vector3d> positions;  // p_0 .. p_N, body origins (module centres)
};

// Rot(axis_j, -alpha): the rotation joint j applies.
Eigen::Matrix3d joint_rotation(int joint, double alpha_rad);

ModuleChain forward_kinematics(std::span<const double> joint_angles_rad, double module_length_m);

}  // namespace gaittrust
