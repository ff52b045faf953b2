#include <cmath>
#include <gaittrust/physics/body_points.hpp>
#include <span>

namespace gaittrust::physics {

namespace {

// The chain's frames in the world at the sample (MuJoCo's bodies).
std::vector<Eigen::Isometry3d> world_frames(const RobotChain& chain, const LocomotionRun& run,
                                            std::size_t sample) {
  // The body model's chain is unrooted: frame 0 is the head body itself.
  RobotChain unrooted = chain;
  unrooted.root_pose = Eigen::Isometry3d::Identity();
  const std::size_t n = static_cast<std::size_t>(run.joints);
  std::vector<Eigen::Isometry3d> frames;
  chain_frames(unrooted, std::span<const double>(run.measured_rad).subspan(sample * n, n), frames);
  for (Eigen::Isometry3d& f : frames) {
    f = run.head[sample] * f;
  }
  return frames;
}

}  // namespace

std::vector<Eigen::Vector3d> body_points(const RobotChain& chain, const LocomotionRun& run,
                                         std::size_t sample) {
  const std::vector<Eigen::Isometry3d> frames = world_frames(chain, run, sample);
  std::vector<Eigen::Vector3d> points;
  points.reserve(chain.points.size());
  for (const ChainPoint& p : chain.points) {
    points.push_back(frames[p.frame] * p.offset_m);
  }
  return points;
}

GaitPose simulated_pose(const RobotChain& chain, const LocomotionRun& run, std::size_t sample) {
  const std::vector<Eigen::Isometry3d> frames = world_frames(chain, run, sample);
  const std::size_t n = static_cast<std::size_t>(run.joints);
  GaitPose pose;
  pose.phase = run.phase[sample];
  pose.joint_angles_rad.assign(run.measured_rad.begin() + static_cast<long>(sample * n),
                               run.measured_rad.begin() + static_cast<long>((sample + 1) * n));
  for (const ChainPoint& p : chain.points) {
    pose.chain.positions.push_back(frames[p.frame] * p.offset_m);
    pose.chain.rotations.push_back(frames[p.frame].linear());
  }
  pose.chassis.origin = run.chassis[sample].translation();
  pose.chassis.axes = run.chassis[sample].linear();
  const Eigen::Isometry3d& camera = run.camera[sample];
  pose.camera_dir = camera.linear().col(2);  // the optical axis
  pose.deviation_deg = angle_between_deg(pose.chassis.axes.col(0), pose.camera_dir);
  pose.chassis_from_camera = run.chassis[sample].inverse() * camera;
  return pose;
}

}  // namespace gaittrust::physics
