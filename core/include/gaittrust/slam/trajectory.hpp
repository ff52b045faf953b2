#pragma once
// Stamped poses: a TUM trajectory (time stamps) or KITTI poses (index order only).
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace gaittrust {

struct StampedPose {
  double timestamp_s = 0.0;  // the row index for KITTI files
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // unit
  Eigen::Isometry3d isometry() const;
};

// The stamped pose of a rigid transform (its rotation re-normalised as a unit quaternion).
StampedPose stamped_pose(double timestamp_s, const Eigen::Isometry3d& pose);

struct Trajectory {
  std::vector<StampedPose> poses;
  bool stamped = true;                // false: KITTI, associated by index
  std::vector<std::string> warnings;  // e.g. a repeated time stamp (the last row is kept)
};

}  // namespace gaittrust
