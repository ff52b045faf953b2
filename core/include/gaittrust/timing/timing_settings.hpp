#pragma once
// What the timing designer is asked (the workbench's Gait timing panel, its sessions and --set):
// which timing (a constant dwell factor or the designed warp), the head speed limit where trusted
// as a blur in px or in deg/s, the camera (exposure, focal length, frame rate) and the rate (the
// base rate outside the slowed phases, or the average rate a whole cycle keeps). The keys, units
// and ranges are the parameter registry's "timing." rows (parameter_registry.hpp).
#include <gaittrust/timing/timing_design.hpp>
#include <string>
#include <string_view>

namespace gaittrust {

enum class TimingMode { dwell = 0, designed = 1 };
enum class TimingLimitKind { blur_px = 0, speed_deg_s = 1 };
enum class TimingRateKind { base = 0, average = 1 };

struct TimingSettings {
  TimingMode mode = TimingMode::designed;
  double dwell_factor = 3.0;  // dwell mode: times slower where G > 0
  double camera_rate_hz = kDefaultCameraFps;
  TimingLimitKind limit = TimingLimitKind::blur_px;
  double blur_px = 2.0;
  double max_speed_deg_s = 100.0;
  double exposure_s = kDefaultExposureS;
  double focal_px = kDefaultFocalPx;
  TimingRateKind rate = TimingRateKind::base;
  double cycles_per_s = 0.5;
  double average_cycles_per_s = 0.25;

  bool operator==(const TimingSettings&) const = default;

  // The head speed limit in deg/s: max_speed_deg_s, or the blur limit's B / (FX * E) converted
  // exactly as `gaittrust timing --blur-px` converts it (blur_limit_deg_s).
  double limit_deg_s() const;
};

// Throws InputError naming `source` and the key when a value is outside the registry's range.
void validate(const TimingSettings& settings, const std::string& source);

// "dwell" / "designed", "blur_px" / "speed_deg_s", "base" / "average": the session's names.
std::string_view timing_mode_name(TimingMode mode);
std::string_view timing_limit_name(TimingLimitKind kind);
std::string_view timing_rate_name(TimingRateKind kind);

}  // namespace gaittrust
