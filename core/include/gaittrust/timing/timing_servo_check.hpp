#pragma once
// What a timing table asks of the servos (conventions.md section 21): the fastest any joint turns
// anywhere in the warped cycle, and the warp's largest phase acceleration. Any table, designed
// for servos or not (the uniform timing, the head-speed designer's steps), is measured alike.
#include <gaittrust/model/gait.hpp>
#include <gaittrust/timing/timing_table.hpp>

namespace gaittrust {

struct TimingServoDemand {
  double peak_joint_speed_rad_s = 0.0;  // exact on every knot segment (|cos| over its range)
  int peak_joint = 0;
  double peak_joint_phase = 0.0;  // the middle of the segment where it is reached
  // The rate change between neighbouring cells of 1/cells phase over the time between their
  // midpoints, cyclic (a rate step between knots is a change within one cell pair).
  double peak_phase_accel_cycles_per_s2 = 0.0;
  double peak_accel_phase = 0.0;  // the cell boundary where it is reached
};

// cells >= 2 (kServoTimingCells: a servo-feasible table's own cells, where its bound is exact).
TimingServoDemand timing_servo_demand(const TimingTable& table, const Gait& gait, int cells);

// The uniform timing at `cycles_per_s`: a table of two knots.
TimingTable uniform_timing(double cycles_per_s, const std::string& gait);

}  // namespace gaittrust
