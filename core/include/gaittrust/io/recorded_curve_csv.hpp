#pragma once
// Curve CSV files (formats.md): the recorded curve's CSV that `gaittrust curve --recording`
// writes, and the one reader of both curve CSVs (the model's `phase,deviation_deg,
// angular_speed_deg_s` and the recorded one), for `trust --curve` and `timing --curve`.
#include <gaittrust/model/curve.hpp>
#include <gaittrust/slam/recorded_curve.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gaittrust::io {

inline constexpr std::string_view kCurveFormat = "gaittrust.curve/1";

// The comment line `# gaittrust.curve/1 source=recording cycles_per_s=... sensor_axis=...
// reference=... recorded_cycles=... poses=...`, the header
// `phase,deviation_deg,angular_speed_deg_s,deviation_min_deg,deviation_max_deg,cycles`, one bin a
// row; an empty bin's numbers (and a bin's speed with no whole step) are left empty.
std::string format_recorded_curve_csv(const RecordedCurve& curve, const std::string& sensor_axis,
                                      const std::string& reference);

struct CurveCsv {
  // temporal_freq_rad_s is 2 pi cycles_per_s when the file gives the rate, else 2 pi (one cycle a
  // second): angular_speed_deg_s(i) is then the file's number either way.
  DeviationCurve curve;
  std::optional<double> cycles_per_s;                        // the comment line's rate
  bool recorded = false;                                     // the six-column form
  std::vector<double> deviation_min_deg, deviation_max_deg;  // recorded only
  std::vector<long long> cycles;                             // recorded only
};

// Strict: a wrong header, a row with a missing, empty or non-finite number, a phase that is not
// row / rows, a deviation outside [0, 180] (or outside its min..max), a negative speed, fewer than
// kMinSamples rows: InputError naming the source and the line.
CurveCsv parse_curve_csv(std::string_view text, const std::string& source);
CurveCsv read_curve_csv(const std::string& path);

}  // namespace gaittrust::io
