#include <algorithm>
#include <cmath>
#include <gaittrust/timing/joint_speed_need.hpp>
#include <numbers>

namespace gaittrust {

namespace {

// Joint j's angle is a(j) * sin(theta0(j) + slope(j) * phase) + offset (conventions.md 2).
struct JointWave {
  double amplitude_rad = 0.0;
  double theta0_rad = 0.0;
  double slope_rad_cycle = 0.0;  // 2 pi k
};

JointWave joint_wave(const Gait& gait, int j) {
  const WaveKind kind = gait.wave_of_joint(j);
  const Wave& w = kind == WaveKind::lateral ? gait.lateral : gait.dorsal;
  JointWave out;
  out.amplitude_rad = w.amplitude_rad + w.amplitude_slope_rad * (j / 2);
  out.theta0_rad =
      w.spatial_freq_rad * (j + 1) + (kind == WaveKind::dorsal ? gait.dorsal_phase_shift_rad : 0.0);
  out.slope_rad_cycle = 2.0 * std::numbers::pi * w.temporal_multiplier;
  return out;
}

// The largest |cos| on [a, b] (a <= b): 1 when a multiple of pi lies in it, else at an end.
double max_abs_cos(double a, double b) {
  if (std::ceil(a / std::numbers::pi) <= std::floor(b / std::numbers::pi)) {
    return 1.0;
  }
  return std::max(std::fabs(std::cos(a)), std::fabs(std::cos(b)));
}

}  // namespace

double joint_rate_rad_cycle(const Gait& gait, int joint, double phase) {
  const JointWave w = joint_wave(gait, joint);
  return w.amplitude_rad * w.slope_rad_cycle * std::cos(w.theta0_rad + w.slope_rad_cycle * phase);
}

double max_joint_rate_rad_cycle(const Gait& gait, int joint) {
  const JointWave w = joint_wave(gait, joint);
  return std::fabs(w.amplitude_rad) * w.slope_rad_cycle;
}

double max_joint_rate_rad_cycle(const Gait& gait, int joint, double from, double to) {
  const JointWave w = joint_wave(gait, joint);
  return std::fabs(w.amplitude_rad) * w.slope_rad_cycle *
         max_abs_cos(w.theta0_rad + w.slope_rad_cycle * from,
                     w.theta0_rad + w.slope_rad_cycle * to);
}

JointSpeedNeed joint_speed_need(const Gait& gait, int cells) {
  JointSpeedNeed out;
  out.rad_cycle.assign(cells, 0.0);
  out.joint.assign(cells, 0);
  for (int j = 0; j < gait.robot.joints; ++j) {
    for (int k = 0; k < cells; ++k) {
      const double need = max_joint_rate_rad_cycle(gait, j, static_cast<double>(k) / cells,
                                                   static_cast<double>(k + 1) / cells);
      if (need > out.rad_cycle[k]) {
        out.rad_cycle[k] = need;
        out.joint[k] = j;
      }
    }
  }
  return out;
}

}  // namespace gaittrust
