#pragma once
// How fast the gait's joints turn per unit of phase (conventions.md section 21): dalpha_j/dphase
// in rad per cycle, exactly from the gait equation. A phase rate of r cycles/s turns joint j at
// |dalpha_j/dphase| * r rad/s, so a joint speed limit W allows at most W / need on a stretch where
// the largest |dalpha_j/dphase| is `need`. (A URDF joint's q = sign * alpha + offset has the same
// speed for sign +-1.)
#include <gaittrust/model/gait.hpp>
#include <vector>

namespace gaittrust {

// The phase derivative of joint j's angle at `phase` (rad per cycle).
double joint_rate_rad_cycle(const Gait& gait, int joint, double phase);

// The largest |dalpha_j/dphase| of joint j over the whole cycle: |A_j| * 2 pi * k (exact).
double max_joint_rate_rad_cycle(const Gait& gait, int joint);

// The largest |dalpha_j/dphase| of joint j on the phase stretch [from, to] (from <= to; exact:
// the peak when the wave's angle passes a multiple of pi inside, else the larger end).
double max_joint_rate_rad_cycle(const Gait& gait, int joint, double from, double to);

// The cycle cut into `cells` equal phase cells [k / cells, (k + 1) / cells): on each, the largest
// |dalpha_j/dphase| of any joint anywhere in the cell (exact: |cos| over the cell's angle range),
// and which joint it is.
struct JointSpeedNeed {
  std::vector<double> rad_cycle;  // per cell
  std::vector<int> joint;         // per cell, the joint with the largest; 0 when none moves
  int cells() const { return static_cast<int>(rad_cycle.size()); }
};

// cells >= 1; the gait valid (validate()).
JointSpeedNeed joint_speed_need(const Gait& gait, int cells);

}  // namespace gaittrust
