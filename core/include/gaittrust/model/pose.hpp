#pragma once
// One gait pose evaluated end to end: joint angles, chain, chassis, head deviation. This is the
// straightforward per-phase path (the 3D view, the simulation); curves use the vectorised kernel.
#include <Eigen/Geometry>
#include <gaittrust/model/gait.hpp>
#include <gaittrust/model/kinematics.hpp>
#include <gaittrust/model/virtual_chassis.hpp>
#include <vector>

namespace gaittrust {

struct GaitPose {
  double phase = 0.0;
  std::vector<double> joint_angles_rad;
  ModuleChain chain;
  ChassisFrame chassis;
  Eigen::Vector3d camera_dir = Eigen::Vector3d::UnitZ();  // R_0 * M * (0, 0, 1), head frame
  double deviation_deg = 0.0;
  // The camera frame (R_0 * M at p_0) expressed in the chassis frame.
  Eigen::Isometry3d chassis_from_camera = Eigen::Isometry3d::Identity();
};

GaitPose evaluate_pose(const Gait& gait, double phase);

// theta = angle between unit vectors a and b in degrees, accurate near 0 and 180 (atan2 form).
double angle_between_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace gaittrust
