#pragma once
// The servo-feasible timing designer (conventions.md section 21): a time warp of the gait cycle
// under which no joint turns faster than a speed limit W anywhere in the cycle, whose phase rate
// changes at most A cycles/s per second (a smooth warp, not steps), and which keeps the head speed
// limit where trusted (the TimingDesigner's limited pieces) when given one.
//
// The cycle is cut into N equal cells, each at one phase rate r_k (a table of N + 1 knots, runs of
// equal rates merged). Each cell's rate is capped: by the base rate C, by W / need_k (need_k the
// largest |dalpha_j/dphase| anywhere in the cell, exact), and by the head designer's limit on any
// piece that overlaps it. A bounded phase acceleration |dr/dt| <= A is |d(r^2)/dphase| <= 2 A; on
// the cells, |r_{k+1}^2 - r_k^2| <= 2 A / N (cyclic), which bounds the rate change between
// neighbouring cells over the time between their midpoints by A. The largest such u = r^2 below
// the caps is their lower envelope, u_k = min_m (cap_m^2 + 2 A d(k, m) / N) (d the cyclic cell
// distance), which is pointwise the fastest, so the shortest cycle: the highest average rate.
// A lower average rate scales every rate by the same c < 1 after finding the C whose cycle is
// just short enough: c^2 keeps every cap and the acceleration bound.
#include <gaittrust/model/gait.hpp>
#include <gaittrust/timing/joint_speed_need.hpp>
#include <gaittrust/timing/timing_design.hpp>
#include <gaittrust/timing/timing_table.hpp>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace gaittrust {

inline constexpr int kServoTimingCells = 4096;

struct ServoLimits {
  // rad/s; infinity: no joint speed limit.
  double max_joint_speed_rad_s = std::numeric_limits<double>::infinity();
  // cycles/s^2; infinity: no bound (rate steps allowed); 0: a constant rate.
  double max_phase_accel_cycles_per_s2 = std::numeric_limits<double>::infinity();
};

// Throws InputError naming `source` unless W > 0 (or infinity) and A >= 0 (or infinity).
void validate(const ServoLimits& limits, const std::string& source);

// The tightest cap at the highest rate: the cell whose rate is lowest before smoothing.
struct ServoTimingBound {
  enum class Kind { none, joint_speed, head_speed } kind = Kind::none;
  int joint = 0;                      // joint_speed: which joint
  double phase = 0.0;                 // the cell's middle
  double rate_cycles_per_s = 0.0;     // the cap there
  double joint_rate_rad_cycle = 0.0;  // joint_speed: its |dalpha/dphase| there
};

class ServoFeasibleDesigner {
 public:
  // head: the head-speed designer whose limited pieces also cap the rate (nullptr: none; it must
  // outlive nothing, its pieces are copied). cells >= 16.
  ServoFeasibleDesigner(const Gait& gait, const ServoLimits& limits,
                        const TimingDesigner* head = nullptr, int cells = kServoTimingCells);

  const ServoLimits& limits() const { return limits_; }
  int cells() const { return static_cast<int>(joint_cap_.size()); }
  // Each cell's phase rate at base rate C (C may be infinity: the caps alone).
  std::vector<double> cell_rates(double base_cycles_per_s) const;
  double cycle_time_s(double base_cycles_per_s) const;
  // The highest average rate (cycles/s) any warp under these limits reaches: 1 / the cycle at
  // C = infinity. Infinity when nothing bounds the rate; a supremum, not reached, when some cells
  // are bounded by nothing (no acceleration bound and no joint moving there).
  double highest_average_rate() const { return highest_; }
  // The tightest cap of either kind; joint_speed: the lowest joint speed cap (kind none when no
  // joint limit).
  ServoTimingBound tightest_bound(ServoTimingBound::Kind kind) const;

  // The warp at base rate C (finite, > 0).
  TimingTable design_base(double base_cycles_per_s, const std::string& gait,
                          const std::string& sensor) const;
  // The warp whose cycle lasts 1 / R s; none when R is above highest_average_rate().
  std::optional<TimingTable> design_average(double average_cycles_per_s, const std::string& gait,
                                            const std::string& sensor) const;

 private:
  TimingTable table_of(const std::vector<double>& rates, double base, const std::string& gait,
                       const std::string& sensor) const;

  ServoLimits limits_;
  JointSpeedNeed need_;
  std::vector<double> joint_cap_, head_cap_;  // per cell, cycles/s (infinity: none)
  std::vector<TimingPiece> trusted_pieces_;
  double head_limit_deg_s_ = 0.0;
  double highest_ = std::numeric_limits<double>::infinity();
};

// The joint speed limit a curve's robot gives (rad/s; infinity: none): its URDF joints' smallest
// velocity limit, else the gait's robot.max_joint_speed_rad_s when > 0. The default of `timing
// --max-joint-speed` and of the workbench's timing tab.
double robot_joint_speed_limit_rad_s(const DeviationCurve& curve);

// The optimiser's question: the highest average rate (cycles/s) the servo-feasible designer
// reaches for this gait and limits, with no head speed limit.
double highest_servo_feasible_rate(const Gait& gait, const ServoLimits& limits);

}  // namespace gaittrust
