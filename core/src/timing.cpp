#include <cmath>
#include <gaittrust/timing.hpp>
#include <numbers>

namespace gaittrust {

DwellTiming dwell_timing(const TrustTable& trust, double temporal_freq_rad_s, double dwell_factor,
                         double camera_rate_hz) {
  DwellTiming t;
  const double omega = std::fabs(temporal_freq_rad_s);
  if (omega <= 0.0) {
    return t;  // a static gait has no cycle
  }
  t.nominal_cycle_time_s = 2.0 * std::numbers::pi / omega;
  const double trusted = trust.trusted_fraction();
  const double dwell = std::max(1.0, dwell_factor);
  t.cycle_time_s = t.nominal_cycle_time_s * ((1.0 - trusted) + trusted * dwell);
  t.trusted_time_share =
      t.cycle_time_s > 0.0 ? t.nominal_cycle_time_s * trusted * dwell / t.cycle_time_s : 0.0;
  t.trusted_frames_per_s = camera_rate_hz * t.trusted_time_share;
  return t;
}

}  // namespace gaittrust
