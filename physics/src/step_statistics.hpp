#pragma once
// What the simulation sums step by step inside the report's window, for the metrics
// (locomotion_metrics.cpp) that the samples alone cannot give.
#include <gaittrust/physics/locomotion.hpp>

namespace gaittrust::physics {

struct StepStatistics {
  long long joint_steps = 0;  // steps x joints in the window
  long long speed_limited = 0, torque_limited = 0, saturated = 0;
  double work_j = 0.0;  // sum |torque * joint speed| dt
  double peak_speed_rad_s = 0.0, commanded_peak_rad_s = 0.0;
  double loaded_speed = 0.0, load = 0.0;  // sum N |v| and sum N over links in contact
  double speed_sum = 0.0;                 // sum |v| over links
  long long speed_count = 0;
};

// The window's first sample: the first whose cycles reach `begin_cycles`.
LocomotionMetrics compute_metrics(const LocomotionRun& run, const StepStatistics& steps,
                                  double begin_s, double total_mass_kg, double gravity_m_s2);

}  // namespace gaittrust::physics
