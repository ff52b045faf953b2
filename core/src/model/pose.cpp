#include <cmath>
#include <gaittrust/model/pose.hpp>

namespace gaittrust {

double angle_between_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / std::numbers::pi;
}

GaitPose evaluate_pose(const Gait& gait, double phase) {
  GaitPose pose;
  pose.phase = phase;
  pose.joint_angles_rad.resize(gait.robot.joints);
  gait.joint_angles_rad(phase, pose.joint_angles_rad);
  pose.chain = forward_kinematics(pose.joint_angles_rad, gait.robot.module_length_m);
  const Eigen::Matrix3d& head = pose.chain.rotations[0];
  pose.chassis = virtual_chassis(pose.chain.positions, head.col(0));
  const Eigen::Matrix3d camera = head * gait.robot.camera_mount.rotation();
  pose.camera_dir = camera.col(2);
  pose.deviation_deg = angle_between_deg(pose.chassis.axes.col(0), pose.camera_dir);
  const Eigen::Matrix3d& v = pose.chassis.axes;
  pose.chassis_from_camera.linear() = v.transpose() * camera;
  pose.chassis_from_camera.translation() =
      v.transpose() * (pose.chain.positions[0] - pose.chassis.origin);
  return pose;
}

}  // namespace gaittrust
