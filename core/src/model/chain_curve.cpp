#include <algorithm>
#include <cmath>
#include <gaittrust/model/chain_curve.hpp>
#include <gaittrust/model/virtual_chassis.hpp>

#include "curve_kernel.hpp"

namespace gaittrust {

namespace {

// The per-sample work of one chain: frames, points, chassis, camera.
struct ChainSampler {
  const Gait& gait;
  const RobotChain& chain;
  Eigen::Matrix3d mount;  // the camera's fixed rotation times the gait's mount M
  std::vector<double> alpha;
  std::vector<Eigen::Isometry3d> frames;
  std::vector<Eigen::Vector3d> points;

  ChainSampler(const Gait& g, const RobotChain& c)
      : gait(g), chain(c), mount(c.camera.rotation * g.robot.camera_mount.rotation()) {
    alpha.resize(static_cast<std::size_t>(c.joint_count()));
    points.resize(c.points.size());
  }

  // The chassis at phase phi (y continuous with *previous when given); camera_frame gets the
  // rotation of the camera's link frame.
  ChassisFrame sample(double phase, const Eigen::Matrix3d* previous,
                      Eigen::Matrix3d& camera_frame) {
    gait.joint_angles_rad(phase, alpha);
    chain_frames(chain, alpha, frames);
    for (std::size_t k = 0; k < points.size(); ++k) {
      const ChainPoint& p = chain.points[k];
      points[k] = frames[static_cast<std::size_t>(p.frame)] * p.offset_m;
    }
    camera_frame = frames[static_cast<std::size_t>(chain.camera.frame)].linear();
    return virtual_chassis(points, frames[0].linear().col(0), previous);
  }
};

// Rotation angle between two rotations A and B: |A - B|_F = 2 sqrt(2) sin(angle / 2).
double rotation_angle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return 2.0 * std::asin(std::min(1.0, std::sqrt((a - b).squaredNorm() / 8.0)));
}

// The vectorised kernel applies (run_chain_kernel) when the head frame is the identity, the
// camera is on the head link and every frame has one point, its own: the built-in chain's and
// every URDF chain's layout.
bool kernel_applies(const RobotChain& chain) {
  if (!chain.root_pose.isApprox(Eigen::Isometry3d::Identity(), 0.0) || chain.camera.frame != 0 ||
      chain.points.size() != chain.joints.size() + 1) {
    return false;
  }
  for (std::size_t k = 0; k < chain.points.size(); ++k) {
    if (chain.points[k].frame != static_cast<int>(k)) {
      return false;
    }
  }
  return true;
}

void to_array(const Eigen::Matrix3d& m, double* out) {
  Eigen::Map<Eigen::Matrix3d> target(out);  // column-major, as the kernel's r[3 * col + row]
  target = m;
}

// The kernel's joints: M(q) = R_o Rot(a, q) = R_o a a^T + cos q R_o (I - a a^T) + sin q R_o [a]x.
void run_kernel(const Gait& gait, const RobotChain& chain, int samples, double* deviation_deg,
                double* speed) {
  detail::KernelInput in;
  detail::fill_kernel_input(gait, samples, in);
  const Eigen::Vector3d dir =
      chain.camera.rotation * gait.robot.camera_mount.rotation() * Eigen::Vector3d::UnitZ();
  for (int k = 0; k < 3; ++k) {
    in.camera_dir[k] = dir(k);
  }
  std::vector<detail::ChainKernelJoint> joints(chain.joints.size());
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const ChainJoint& cj = chain.joints[j];
    detail::ChainKernelJoint& kj = joints[j];
    kj.sign = cj.sign;
    kj.offset_rad = cj.offset_rad;
    const Eigen::Matrix3d ro = cj.origin.linear();
    const Eigen::Matrix3d aa = cj.axis * cj.axis.transpose();
    Eigen::Matrix3d cross;
    cross << 0.0, -cj.axis.z(), cj.axis.y(), cj.axis.z(), 0.0, -cj.axis.x(), -cj.axis.y(),
        cj.axis.x(), 0.0;
    to_array(ro * aa, kj.a);
    to_array(ro * (Eigen::Matrix3d::Identity() - aa), kj.b);
    to_array(ro * cross, kj.c);
    Eigen::Map<Eigen::Vector3d>(kj.t) = cj.origin.translation();
    Eigen::Map<Eigen::Vector3d>(kj.point) = chain.points[j + 1].offset_m;
  }
  const Eigen::Vector3d head = chain.points[0].offset_m;
  detail::KernelBuffers buffers;
  detail::run_chain_kernel(in, joints, head.data(), buffers, deviation_deg, speed);
}

// Sample by sample with Eigen: any chain.
void sample_by_sample(const Gait& gait, const RobotChain& chain, int samples, DeviationCurve& out,
                      bool speed) {
  ChainSampler sampler(gait, chain);
  // W_i = V_i^T R_camera,i: the camera frame seen from the chassis, up to the fixed mount, which
  // conjugates the rotation between samples and leaves its angle unchanged.
  std::vector<Eigen::Matrix3d> seen(speed ? static_cast<std::size_t>(samples) : 0);
  Eigen::Matrix3d previous = Eigen::Matrix3d::Identity(), camera_frame, first_axes;
  for (int i = 0; i < samples; ++i) {
    const ChassisFrame c =
        sampler.sample(static_cast<double>(i) / samples, i > 0 ? &previous : nullptr, camera_frame);
    const Eigen::Vector3d d = camera_frame * sampler.mount.col(2);
    out.deviation_deg[static_cast<std::size_t>(i)] = angle_between_deg(c.axes.col(0), d);
    previous = c.axes;
    if (i == 0) {
      first_axes = c.axes;
    }
    if (speed) {
      seen[static_cast<std::size_t>(i)] = c.axes.transpose() * camera_frame;
    }
  }
  if (speed) {
    for (int i = 0; i + 1 < samples; ++i) {
      out.angular_speed_rad_cycle[static_cast<std::size_t>(i)] =
          rotation_angle(seen[static_cast<std::size_t>(i)], seen[static_cast<std::size_t>(i + 1)]) *
          samples;
    }
    // The wrapping step: sample 0 re-signed to be continuous with the last sample.
    Eigen::Matrix3d w0 = seen[0];
    const std::size_t last = static_cast<std::size_t>(samples - 1);
    if (first_axes.col(1).dot(previous.col(1)) < 0.0) {
      w0.row(1) = -w0.row(1);  // y and z = x cross y flip together
      w0.row(2) = -w0.row(2);
    }
    out.angular_speed_rad_cycle[last] = rotation_angle(seen[last], w0) * samples;
  }
}

}  // namespace

void compute_curve(const Gait& gait, const std::shared_ptr<const RobotChain>& robot, int samples,
                   DeviationCurve& out, CurveParts parts) {
  const RobotChain& chain = *robot;
  const bool speed = parts == CurveParts::deviation_and_speed;
  out.samples = samples;
  out.temporal_freq_rad_s = gait.temporal_freq_rad_s;
  out.deviation_deg.resize(static_cast<std::size_t>(samples));
  out.angular_speed_rad_cycle.resize(speed ? static_cast<std::size_t>(samples) : 0);
  if (kernel_applies(chain)) {
    run_kernel(gait, chain, samples, out.deviation_deg.data(),
               speed ? out.angular_speed_rad_cycle.data() : nullptr);
  } else {
    sample_by_sample(gait, chain, samples, out, speed);
  }
  if (!speed) {
    out.gait.reset();
  } else if (!out.gait || !(*out.gait == gait)) {
    out.gait = std::make_shared<const Gait>(gait);
  }
  out.robot = robot;
}

DeviationCurve compute_curve(const Gait& gait, const std::shared_ptr<const RobotChain>& robot,
                             int samples) {
  if (!robot) {
    return compute_curve(gait, samples);
  }
  DeviationCurve curve;
  compute_curve(gait, robot, samples, curve);
  return curve;
}

GaitPose evaluate_pose(const Gait& gait, const RobotChain& robot, double phase) {
  ChainSampler sampler(gait, robot);
  GaitPose pose;
  pose.phase = phase;
  Eigen::Matrix3d camera_frame;
  pose.chassis = sampler.sample(phase, nullptr, camera_frame);
  pose.joint_angles_rad = sampler.alpha;
  pose.chain.positions = sampler.points;
  for (const ChainPoint& p : robot.points) {
    pose.chain.rotations.push_back(sampler.frames[static_cast<std::size_t>(p.frame)].linear());
  }
  const Eigen::Matrix3d camera = camera_frame * sampler.mount;
  pose.camera_dir = camera.col(2);
  pose.deviation_deg = angle_between_deg(pose.chassis.axes.col(0), pose.camera_dir);
  const Eigen::Matrix3d& v = pose.chassis.axes;
  const Eigen::Vector3d camera_origin =
      sampler.frames[static_cast<std::size_t>(robot.camera.frame)].translation();
  pose.chassis_from_camera.linear() = v.transpose() * camera;
  pose.chassis_from_camera.translation() = v.transpose() * (camera_origin - pose.chassis.origin);
  return pose;
}

}  // namespace gaittrust
