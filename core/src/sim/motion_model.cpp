#include <algorithm>
#include <cmath>
#include <gaittrust/model/chain_curve.hpp>
#include <gaittrust/model/pose.hpp>
#include <gaittrust/sim/motion_model.hpp>
#include <numbers>
#include <stdexcept>

namespace gaittrust {

namespace {

// Whole cycles plus the phase within the current one, for a periodic warp with period
// `period` (in the warp's own time unit) and its phase function over one period. The phase
// function wraps to 0 at the period's end; near the end that is read as 1, so the count stays
// continuous and increasing.
template <class PhaseWithin>
double cycles_of_warp(double time, double period, const PhaseWithin& phase_within) {
  double k = std::floor(time / period);
  double r = time - k * period;
  if (r < 0.0) {
    k -= 1.0;
    r += period;
  } else if (r >= period) {
    k += 1.0;
    r -= period;
  }
  double p = phase_within(r);
  if (r > 0.5 * period && p < 0.5) {
    p += 1.0;
  }
  return k + p;
}

}  // namespace

MotionModel::MotionModel(Gait gait, const MotionSettings& settings)
    : gait_(std::move(gait)), settings_(settings) {
  if (settings_.kind == MotionKind::physics) {
    throw std::invalid_argument("MotionModel: physics motion comes from a physics run");
  }
  // The lowest module centre (in the chassis frame, z up) over a cycle, sampled finely.
  double lowest = 0.0;
  for (int k = 0; k < 720; ++k) {
    const GaitPose p = pose_at(k / 720.0);
    for (const auto& q : p.chain.positions) {
      lowest = std::min(lowest, (p.chassis.axes.transpose() * (q - p.chassis.origin)).z());
    }
  }
  height_m_ = settings_.clearance_m - lowest;
  const bool dwell = settings_.dwell_table && settings_.dwell_factor > 1.0;
  if (settings_.timing) {
    if (dwell) {
      throw std::invalid_argument("MotionModel: a dwell and a timing table together");
    }
    return;  // the table gives the phase; omega is not used
  }
  const double cycles_per_s = std::fabs(gait_.temporal_freq_rad_s) / (2.0 * std::numbers::pi);
  if (!(cycles_per_s > 0.0)) {
    throw std::invalid_argument("MotionModel: the gait does not move");
  }
  nominal_cycle_s_ = 1.0 / cycles_per_s;
  if (dwell) {
    dwell_.emplace(*settings_.dwell_table, settings_.dwell_factor);
  }
}

MotionModel::MotionModel(Gait gait, MotionDirection direction, double speed_m_s, double clearance_m,
                         std::optional<TrustTable> dwell_table, double dwell_factor)
    : MotionModel(std::move(gait), [&] {
        MotionSettings s;
        s.direction = direction;
        s.speed_m_s = speed_m_s;
        s.clearance_m = clearance_m;
        s.dwell_table = std::move(dwell_table);
        s.dwell_factor = dwell_factor;
        return s;
      }()) {}

double MotionModel::phase_at(double t_s) const {
  if (settings_.timing) {
    return settings_.timing->phase_at(t_s);
  }
  const double cycles = t_s / nominal_cycle_s_;
  double phase = dwell_ ? dwell_->phase_at(cycles) : cycles - std::floor(cycles);
  // A negative temporal frequency runs the phase backwards (conventions.md 2).
  if (gait_.temporal_freq_rad_s < 0.0) {
    phase = 1.0 - phase;
  }
  return wrap_phase(phase);
}

double MotionModel::cycles_at(double t_s) const {
  if (settings_.timing) {
    const TimingTable& table = *settings_.timing;
    return cycles_of_warp(t_s, table.cycle_time_s, [&](double r) { return table.phase_at(r); });
  }
  const double nominal = t_s / nominal_cycle_s_;
  if (!dwell_) {
    return nominal;
  }
  return cycles_of_warp(nominal, dwell_->cycle(), [&](double r) { return dwell_->phase_at(r); });
}

Eigen::Isometry3d MotionModel::world_from_chassis(double t_s) const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  const double d = settings_.kind == MotionKind::constant ? settings_.speed_m_s * t_s
                                                          : settings_.stride_m * cycles_at(t_s);
  t.translation() = settings_.direction == MotionDirection::forward
                        ? Eigen::Vector3d(d, 0.0, height_m_)
                        : Eigen::Vector3d(0.0, d, height_m_);
  return t;
}

Eigen::Isometry3d MotionModel::world_from_camera(double t_s) const {
  // The head's camera frame has y up (a straight snake's camera y is the chassis z); the optical
  // frame turns it half a turn about the optical axis, so x is right and y down.
  Eigen::Isometry3d optical = Eigen::Isometry3d::Identity();
  optical.linear().diagonal() << -1.0, -1.0, 1.0;
  return world_from_chassis(t_s) * pose_at(phase_at(t_s)).chassis_from_camera * optical;
}

GaitPose MotionModel::pose_at(double phase) const {
  return settings_.robot ? evaluate_pose(gait_, *settings_.robot, phase)
                         : evaluate_pose(gait_, phase);
}

}  // namespace gaittrust
