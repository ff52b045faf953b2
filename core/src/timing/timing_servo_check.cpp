#include <algorithm>
#include <cmath>
#include <gaittrust/timing/joint_speed_need.hpp>
#include <gaittrust/timing/timing_servo_check.hpp>
#include <vector>

namespace gaittrust {

namespace {

// Per knot segment, the largest joint speed on it (exact), and where.
void peak_joint_speed(const TimingTable& t, const Gait& gait, TimingServoDemand& d) {
  for (std::size_t s = 0; s + 1 < t.knot_phase.size(); ++s) {
    const double a = t.knot_phase[s], b = t.knot_phase[s + 1];
    const double rate = (b - a) / (t.knot_time_s[s + 1] - t.knot_time_s[s]);
    for (int j = 0; j < gait.robot.joints; ++j) {
      const double speed = max_joint_rate_rad_cycle(gait, j, a, b) * rate;
      if (speed > d.peak_joint_speed_rad_s) {
        d.peak_joint_speed_rad_s = speed;
        d.peak_joint = j;
        d.peak_joint_phase = 0.5 * (a + b);
      }
    }
  }
}

// The rate of each of `cells` equal cells (its width over the time the table takes across it),
// then the change between neighbours over the time between their midpoints.
void peak_phase_accel(const TimingTable& t, int cells, TimingServoDemand& d) {
  std::vector<double> rate(cells);
  double before = 0.0;
  for (int k = 0; k < cells; ++k) {
    const double after =
        k + 1 == cells ? t.cycle_time_s : t.time_at(static_cast<double>(k + 1) / cells);
    rate[k] = (1.0 / cells) / (after - before);
    before = after;
  }
  const double half = 0.5 / cells;
  for (int k = 0; k < cells; ++k) {
    const double r0 = rate[(k + cells - 1) % cells], r1 = rate[k];
    const double accel = std::fabs(r1 - r0) / (half / r0 + half / r1);
    if (accel > d.peak_phase_accel_cycles_per_s2) {
      d.peak_phase_accel_cycles_per_s2 = accel;
      d.peak_accel_phase = static_cast<double>(k) / cells;
    }
  }
}

}  // namespace

TimingServoDemand timing_servo_demand(const TimingTable& table, const Gait& gait, int cells) {
  TimingServoDemand d;
  peak_joint_speed(table, gait, d);
  peak_phase_accel(table, std::max(cells, 2), d);
  return d;
}

TimingTable uniform_timing(double cycles_per_s, const std::string& gait) {
  TimingTable t;
  t.gait = gait;
  t.base_cycles_per_s = cycles_per_s;
  t.cycle_time_s = 1.0 / cycles_per_s;
  t.knot_time_s = {0.0, t.cycle_time_s};
  return t;
}

}  // namespace gaittrust
