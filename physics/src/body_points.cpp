#include <gaittrust/physics/body_points.hpp>
#include <span>

namespace gaittrust::physics {

std::vector<Eigen::Vector3d> body_points(const RobotChain& chain, const LocomotionRun& run,
                                         std::size_t sample) {
  // The body model's chain is unrooted: frame 0 is the head body itself.
  RobotChain unrooted = chain;
  unrooted.root_pose = Eigen::Isometry3d::Identity();
  const std::size_t n = static_cast<std::size_t>(run.joints);
  std::vector<Eigen::Isometry3d> frames;
  chain_frames(unrooted, std::span<const double>(run.measured_rad).subspan(sample * n, n), frames);
  std::vector<Eigen::Vector3d> points;
  points.reserve(chain.points.size());
  for (const ChainPoint& p : chain.points) {
    points.push_back(run.head[sample] * frames[p.frame] * p.offset_m);
  }
  return points;
}

}  // namespace gaittrust::physics
