#pragma once
// The paper's pseudo motion model: the virtual chassis moves through the world at a constant
// speed along its own x axis (forward, slithering) or y axis (sideways, sidewinding), its axes
// fixed to the world's (chassis x = world +x, y = +y, z = +z). The camera pose in the world is
// T_world_chassis(t) * T_chassis_camera(phase(t)), the second from the gait's kinematics and
// camera mount (GaitPose::chassis_from_camera), with phase(t) from the gait's temporal frequency;
// an optional dwell factor slows the phase inside the trusted regions (gait timing).
// Camera frame: z the optical axis (TUM convention), x and y the head frame's under the mount.
#include <Eigen/Geometry>
#include <gaittrust/gait.hpp>
#include <gaittrust/trust.hpp>
#include <optional>
#include <vector>

namespace gaittrust {

enum class MotionDirection { forward, sideways };

class MotionModel {
 public:
  // dwell: with a table and a factor > 1, the phase advances `factor` times slower where G > 0.
  MotionModel(Gait gait, MotionDirection direction, double speed_m_s, double chassis_height_m,
              std::optional<TrustTable> dwell_table = std::nullopt, double dwell_factor = 1.0);

  const Gait& gait() const { return gait_; }
  // Gait phase in [0, 1) at time t >= 0 (phase 0 at t = 0).
  double phase_at(double t_s) const;
  Eigen::Isometry3d world_from_chassis(double t_s) const;
  Eigen::Isometry3d world_from_camera(double t_s) const;

 private:
  Gait gait_;
  MotionDirection direction_;
  double speed_m_s_, height_m_;
  // With a dwell: the knots of the piecewise-linear time warp within one cycle (phase, time).
  std::vector<double> knot_phase_, knot_time_;
  double cycle_s_ = 1.0;
};

}  // namespace gaittrust
