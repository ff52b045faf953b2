#pragma once
// Shared helpers for the unit tests: random valid gaits and paths to the built programs.
#include <gaittrust/model/gait.hpp>
#include <random>
#include <string>

namespace test_support {

inline gaittrust::Gait random_gait(std::mt19937& rng, int joints = 16) {
  std::uniform_real_distribution<double> amp(0.05, 0.9), freq(-1.2, 1.2), off(-0.3, 0.3),
      shift(-3.1, 3.1), pitch(-40, 40), slope(-0.05, 0.05);
  std::uniform_int_distribution<int> k(1, 3), first(0, 1);
  gaittrust::Gait g;
  g.name = "random";
  g.robot.joints = joints;
  g.robot.first_joint = first(rng) ? gaittrust::WaveKind::lateral : gaittrust::WaveKind::dorsal;
  g.robot.camera_mount.pitch_deg = pitch(rng);
  g.robot.camera_mount.yaw_deg = pitch(rng);
  for (gaittrust::Wave* w : {&g.lateral, &g.dorsal}) {
    w->amplitude_rad = amp(rng);
    w->amplitude_slope_rad = slope(rng);
    w->spatial_freq_rad = freq(rng);
    w->offset_rad = off(rng);
    w->temporal_multiplier = k(rng);
  }
  g.dorsal_phase_shift_rad = shift(rng);
  return g;
}

inline gaittrust::Gait straight_gait(int joints = 16) {
  gaittrust::Gait g;
  g.name = "straight";
  g.robot.joints = joints;
  return g;
}

}  // namespace test_support
