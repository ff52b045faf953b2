#include <Eigen/Geometry>
#include <gaittrust/model/kinematics.hpp>

namespace gaittrust {

Eigen::Matrix3d joint_rotation(int joint, double alpha_rad) {
  const Eigen::Vector3d axis =
      (joint % 2 == 0) ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return Eigen::AngleAxisd(-alpha_rad, axis).toRotationMatrix();
}

ModuleChain forward_kinematics(std::span<const double> joint_angles_rad, double module_length_m) {
  const std::size_t n = joint_angles_rad.size();
  ModuleChain chain;
  chain.rotations.resize(n + 1);
  chain.positions.resize(n + 1);
  chain.rotations[0].setIdentity();
  chain.positions[0].setZero();
  const Eigen::Vector3d half(0.0, 0.0, -0.5 * module_length_m);
  for (std::size_t j = 0; j < n; ++j) {
    const Eigen::Vector3d joint = chain.positions[j] + chain.rotations[j] * half;
    chain.rotations[j + 1] =
        chain.rotations[j] * joint_rotation(static_cast<int>(j), joint_angles_rad[j]);
    chain.positions[j + 1] = joint + chain.rotations[j + 1] * half;
  }
  return chain;
}

}  // namespace gaittrust
