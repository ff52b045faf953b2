#include "sim/sampled_camera_path.hpp"

#include <algorithm>
#include <stdexcept>

namespace gaittrust::sim {

SampledCameraPath::SampledCameraPath(std::vector<double> time_s,
                                     std::vector<Eigen::Isometry3d> world_from_camera,
                                     std::function<double(double)> phase)
    : time_s_(std::move(time_s)), poses_(std::move(world_from_camera)), phase_(std::move(phase)) {
  if (time_s_.empty() || time_s_.size() != poses_.size() || !phase_) {
    throw std::invalid_argument("SampledCameraPath: expected as many poses as times, and a phase");
  }
  for (std::size_t i = 1; i < time_s_.size(); ++i) {
    if (!(time_s_[i] > time_s_[i - 1])) {
      throw std::invalid_argument("SampledCameraPath: expected increasing times");
    }
  }
}

Eigen::Isometry3d SampledCameraPath::world_from_camera(double t_s) const {
  const auto upper = std::upper_bound(time_s_.begin(), time_s_.end(), t_s);
  if (upper == time_s_.begin()) {
    return poses_.front();
  }
  if (upper == time_s_.end()) {
    return poses_.back();
  }
  const std::size_t k = static_cast<std::size_t>(upper - time_s_.begin()), i = k - 1;
  const double w = (t_s - time_s_[i]) / (time_s_[k] - time_s_[i]);
  if (w == 0.0) {
    return poses_[i];  // at a sample: its pose exactly
  }
  const Eigen::Quaterniond a(poses_[i].linear()), b(poses_[k].linear());
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = a.slerp(w, b).normalized().toRotationMatrix();
  pose.translation() = (1.0 - w) * poses_[i].translation() + w * poses_[k].translation();
  return pose;
}

}  // namespace gaittrust::sim
