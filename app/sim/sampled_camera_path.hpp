#pragma once
// The camera's path as a physics run sampled it (`simulate --motion physics`): poses at
// increasing times, read between two samples with the position linear and the orientation
// slerped, before the first sample as the first and after the last as the last (the body rests
// in its first pose before t = 0). The gait phase comes from the drive's own function, as the
// robot's controller knows it, not from the body (whose joints lag the commands).
#include <Eigen/Geometry>
#include <functional>
#include <vector>

namespace gaittrust::sim {

class SampledCameraPath {
 public:
  // std::invalid_argument for no samples, sizes that differ or times that do not increase.
  SampledCameraPath(std::vector<double> time_s, std::vector<Eigen::Isometry3d> world_from_camera,
                    std::function<double(double t_s)> phase);
  Eigen::Isometry3d world_from_camera(double t_s) const;
  double phase_at(double t_s) const { return phase_(t_s); }
  double end_s() const { return time_s_.back(); }

 private:
  std::vector<double> time_s_;
  std::vector<Eigen::Isometry3d> poses_;
  std::function<double(double)> phase_;
};

}  // namespace gaittrust::sim
