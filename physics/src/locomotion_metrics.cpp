// The report's numbers from the samples and the step sums (docs/physics.md "The report").
#include <cmath>
#include <limits>
#include <numbers>

#include "step_statistics.hpp"

namespace gaittrust::physics {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// The chassis long axis projected on the floor, unit (zero when it stands upright).
Eigen::Vector2d floor_axis(const Eigen::Isometry3d& chassis) {
  const Eigen::Vector2d a = chassis.linear().col(0).head<2>();
  return a.norm() > 1e-9 ? Eigen::Vector2d(a.normalized()) : Eigen::Vector2d::Zero();
}

double signed_angle(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  return std::atan2(from.x() * to.y() - from.y() * to.x(), from.dot(to));
}

void joint_tracking(const LocomotionRun& run, std::size_t first, LocomotionMetrics& m) {
  const std::size_t n = static_cast<std::size_t>(run.joints);
  const std::size_t rows = run.time_s.size() - first;
  m.joints.assign(n, JointTracking{});
  double sum_sq = 0.0, measured_sd = 0.0, commanded_sd = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    double err_sq = 0.0, max_err = 0.0, mean_m = 0.0, mean_c = 0.0;
    for (std::size_t i = first; i < run.time_s.size(); ++i) {
      const double e = run.measured_rad[i * n + j] - run.commanded_rad[i * n + j];
      err_sq += e * e;
      max_err = std::max(max_err, std::abs(e));
      mean_m += run.measured_rad[i * n + j] / rows;
      mean_c += run.commanded_rad[i * n + j] / rows;
    }
    double var_m = 0.0, var_c = 0.0;
    for (std::size_t i = first; i < run.time_s.size(); ++i) {
      var_m += std::pow(run.measured_rad[i * n + j] - mean_m, 2) / rows;
      var_c += std::pow(run.commanded_rad[i * n + j] - mean_c, 2) / rows;
    }
    m.joints[j].rms_rad = std::sqrt(err_sq / rows);
    m.joints[j].max_rad = max_err;
    m.joints[j].amplitude_ratio = var_c > 0.0 ? std::sqrt(var_m / var_c) : 0.0;
    sum_sq += err_sq;
    measured_sd += std::sqrt(var_m);
    commanded_sd += std::sqrt(var_c);
  }
  m.joint_tracking_rms_rad = std::sqrt(sum_sq / (rows * n));
  m.amplitude_ratio = commanded_sd > 0.0 ? measured_sd / commanded_sd : 0.0;
}

}  // namespace

LocomotionMetrics compute_metrics(const LocomotionRun& run, const StepStatistics& steps,
                                  double begin_s, double total_mass_kg, double gravity_m_s2) {
  LocomotionMetrics m;
  std::size_t first = 0;
  while (first + 1 < run.time_s.size() && run.time_s[first] < begin_s - 1e-9) {
    ++first;
  }
  const std::size_t last = run.time_s.size() - 1;
  m.window_begin_s = run.time_s[first];
  m.window_end_s = run.time_s[last];
  m.window_cycles = run.cycles[last] - run.cycles[first];
  const Eigen::Vector2d travel =
      (run.chassis[last].translation() - run.chassis[first].translation()).head<2>();
  const double cycles = m.window_cycles > 0.0 ? m.window_cycles : 1.0;
  m.distance_m_per_cycle = travel.norm() / cycles;
  const double span_s = m.window_end_s - m.window_begin_s;
  m.speed_m_s = span_s > 0.0 ? travel.norm() / span_s : 0.0;
  // The long axis over the window (the mean of its floor directions), and its turn.
  Eigen::Vector2d mean_axis = Eigen::Vector2d::Zero();
  double turn = 0.0;
  for (std::size_t i = first; i <= last; ++i) {
    mean_axis += floor_axis(run.chassis[i]);
    if (i > first) {
      turn += signed_angle(floor_axis(run.chassis[i - 1]), floor_axis(run.chassis[i]));
    }
  }
  m.direction_deg = travel.norm() > 0.0 && mean_axis.norm() > 0.0
                        ? signed_angle(mean_axis.normalized(), travel.normalized()) * kDeg
                        : 0.0;
  m.heading_change_deg_per_cycle = turn * kDeg / cycles;
  m.slip = steps.load > 0.0 && steps.speed_sum > 0.0
               ? (steps.loaded_speed / steps.load) / (steps.speed_sum / steps.speed_count)
               : 0.0;
  joint_tracking(run, first, m);
  m.peak_joint_speed_rad_s = steps.peak_speed_rad_s;
  m.commanded_peak_joint_speed_rad_s = steps.commanded_peak_rad_s;
  const double js = steps.joint_steps > 0 ? static_cast<double>(steps.joint_steps) : 1.0;
  m.speed_limited_share = steps.speed_limited / js;
  m.torque_limited_share = steps.torque_limited / js;
  m.saturation_share = steps.saturated / js;
  m.mechanical_work_j = steps.work_j;
  m.total_mass_kg = total_mass_kg;
  const double distance = travel.norm();
  m.cost_of_transport = distance > 0.0 ? steps.work_j / (total_mass_kg * gravity_m_s2 * distance)
                                       : std::numeric_limits<double>::infinity();
  return m;
}

double LocomotionRun::realtime_factor() const {
  const double simulated = time_s.empty() ? 0.0 : time_s.back() - time_s.front();
  return wall_s > 0.0 ? simulated / wall_s : 0.0;
}

}  // namespace gaittrust::physics
