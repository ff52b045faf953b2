#include <gaittrust/slam/trajectory.hpp>

namespace gaittrust {

Eigen::Isometry3d StampedPose::isometry() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = orientation.toRotationMatrix();
  t.translation() = position;
  return t;
}

StampedPose stamped_pose(double timestamp_s, const Eigen::Isometry3d& pose) {
  StampedPose p;
  p.timestamp_s = timestamp_s;
  p.position = pose.translation();
  p.orientation = Eigen::Quaterniond(pose.linear()).normalized();
  return p;
}

}  // namespace gaittrust
