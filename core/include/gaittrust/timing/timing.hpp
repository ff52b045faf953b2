#pragma once
// Gait timing (the paper's section VI): slow the gait down by a dwell factor inside the trusted
// regions so the camera gathers more trusted frames, and run the rest of the cycle at full speed.
// DwellWarp is the one implementation of that slowing: the motion model, the timing summary and
// the workbench's playback all use it.
#include <gaittrust/trust/trust.hpp>
#include <vector>

namespace gaittrust {

// The phase <-> time warp of a dwell over one cycle: piecewise linear, the phase advancing
// dwell_factor times slower on the pieces where G > 0. The pieces end at a step table's interval
// ends, or at a sampled table's samples (G is linear between them, so a piece is trusted when
// either end is); each piece is trusted or not by G at its middle. Times are in nominal cycles (a
// cycle without the dwell lasts 1); dwell_factor < 1 counts as 1.
class DwellWarp {
 public:
  DwellWarp(const TrustTable& trust, double dwell_factor);

  double cycle() const { return knot_time_.back(); }     // one cycle with the dwell
  double trusted_time() const { return trusted_time_; }  // of it, the time where G > 0
  // The time from phase 0 to `phase` (wrapped into [0, 1)), in [0, cycle()).
  double time_at(double phase) const;
  // The phase reached after `time` nominal cycles from phase 0 (any real time), in [0, 1).
  double phase_at(double time) const;
  // The phase reached from `phase` after `time` more nominal cycles (playback).
  double advance(double phase, double time) const { return phase_at(time_at(phase) + time); }
  // The knots: phases from 0 to 1 and their times from 0 to cycle(), both increasing.
  const std::vector<double>& knot_phase() const { return knot_phase_; }
  const std::vector<double>& knot_time() const { return knot_time_; }

 private:
  std::vector<double> knot_phase_{0.0, 1.0}, knot_time_{0.0, 1.0};  // increasing, from 0 to 1
  double trusted_time_ = 0.0;
};

struct DwellTiming {
  double cycle_time_s = 0.0;  // one cycle with the dwell
  double nominal_cycle_time_s = 0.0;
  double trusted_time_share = 0.0;  // share of the cycle's time spent where G > 0
  double trusted_frames_per_s = 0.0;
};

// dwell_factor >= 1: the phase advances dwell_factor times slower where G > 0.
// camera_rate_hz: frames per second of the camera. temporal_freq_rad_s: the gait's omega.
DwellTiming dwell_timing(const TrustTable& trust, double temporal_freq_rad_s, double dwell_factor,
                         double camera_rate_hz);

}  // namespace gaittrust
