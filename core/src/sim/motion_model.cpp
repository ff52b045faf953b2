#include <algorithm>
#include <cmath>
#include <gaittrust/pose.hpp>
#include <gaittrust/sim/motion_model.hpp>
#include <numbers>
#include <stdexcept>

namespace gaittrust {

MotionModel::MotionModel(Gait gait, MotionDirection direction, double speed_m_s, double clearance_m,
                         std::optional<TrustTable> dwell_table, double dwell_factor)
    : gait_(std::move(gait)), direction_(direction), speed_m_s_(speed_m_s) {
  // The lowest module centre (in the chassis frame, z up) over a cycle, sampled finely.
  double lowest = 0.0;
  for (int k = 0; k < 720; ++k) {
    const GaitPose p = evaluate_pose(gait_, k / 720.0);
    for (const auto& q : p.chain.positions) {
      lowest = std::min(lowest, (p.chassis.axes.transpose() * (q - p.chassis.origin)).z());
    }
  }
  height_m_ = clearance_m - lowest;
  const double cycles_per_s = std::fabs(gait_.temporal_freq_rad_s) / (2.0 * std::numbers::pi);
  if (!(cycles_per_s > 0.0)) {
    throw std::invalid_argument("MotionModel: the gait does not move");
  }
  nominal_cycle_s_ = 1.0 / cycles_per_s;
  if (dwell_table && dwell_factor > 1.0) {
    dwell_.emplace(*dwell_table, dwell_factor);
  }
}

double MotionModel::phase_at(double t_s) const {
  const double cycles = t_s / nominal_cycle_s_;
  double phase = dwell_ ? dwell_->phase_at(cycles) : cycles - std::floor(cycles);
  // A negative temporal frequency runs the phase backwards (conventions.md 2).
  if (gait_.temporal_freq_rad_s < 0.0) {
    phase = 1.0 - phase;
  }
  return wrap_phase(phase);
}

Eigen::Isometry3d MotionModel::world_from_chassis(double t_s) const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  const double d = speed_m_s_ * t_s;
  t.translation() = direction_ == MotionDirection::forward ? Eigen::Vector3d(d, 0.0, height_m_)
                                                           : Eigen::Vector3d(0.0, d, height_m_);
  return t;
}

Eigen::Isometry3d MotionModel::world_from_camera(double t_s) const {
  // The head's camera frame has y up (a straight snake's camera y is the chassis z); the optical
  // frame turns it half a turn about the optical axis, so x is right and y down.
  Eigen::Isometry3d optical = Eigen::Isometry3d::Identity();
  optical.linear().diagonal() << -1.0, -1.0, 1.0;
  return world_from_chassis(t_s) * evaluate_pose(gait_, phase_at(t_s)).chassis_from_camera *
         optical;
}

}  // namespace gaittrust
