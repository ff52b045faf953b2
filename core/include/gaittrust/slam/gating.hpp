#pragma once
// Gating a trajectory by the trust function (the paper's use of G in a SLAM front end): each pose
// gets the gait phase at its time stamp, poses with G = 0 are dropped, the others keep G as a
// weight (eq. 3 scales information by it).
#include <functional>
#include <gaittrust/slam/phase_log.hpp>
#include <gaittrust/slam/trajectory.hpp>
#include <gaittrust/trust/trust.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gaittrust {

// phase(t) = frac((t - t0) * omega / 2 pi) for a gait's temporal frequency omega.
std::function<std::optional<double>(double)> gait_phase_source(double temporal_freq_rad_s,
                                                               double t0_s);

struct GatedTrajectory {
  Trajectory kept;
  std::vector<double> trust;          // G of each kept pose (> 0)
  std::size_t dropped = 0;            // G = 0
  std::size_t outside_phase_log = 0;  // no phase known at the pose's time: dropped too
};

GatedTrajectory gate_trajectory(const Trajectory& trajectory,
                                const std::function<std::optional<double>(double)>& phase_at,
                                const TrustTable& trust);

}  // namespace gaittrust
