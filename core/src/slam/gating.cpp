#include <algorithm>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/slam/gating.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <numbers>

namespace gaittrust {

std::function<std::optional<double>(double)> gait_phase_source(double temporal_freq_rad_s,
                                                               double t0_s) {
  return [=](double t) -> std::optional<double> {
    return wrap_phase((t - t0_s) * temporal_freq_rad_s / (2.0 * std::numbers::pi));
  };
}

GatedTrajectory gate_trajectory(const Trajectory& trajectory,
                                const std::function<std::optional<double>(double)>& phase_at,
                                const TrustTable& trust) {
  GatedTrajectory out;
  out.kept.stamped = trajectory.stamped;
  for (const auto& p : trajectory.poses) {
    const auto phase = phase_at(p.timestamp_s);
    if (!phase) {
      ++out.outside_phase_log;
      continue;
    }
    const double g = trust.evaluate(*phase);
    if (g <= 0.0) {
      ++out.dropped;
      continue;
    }
    out.kept.poses.push_back(p);
    out.trust.push_back(g);
  }
  return out;
}

}  // namespace gaittrust
