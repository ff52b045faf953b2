#pragma once
// Gait timing (the paper's section VI): slow the gait down by a dwell factor inside the trusted
// regions so the camera gathers more trusted frames, and run the rest of the cycle at full speed.
#include <gaittrust/trust.hpp>

namespace gaittrust {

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
