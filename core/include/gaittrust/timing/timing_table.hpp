#pragma once
// A gait timing table (formats.md, gaittrust.timing/1): one cycle's phase <-> time warp, as knots
// strictly increasing in both phase and time from (0, 0) to (1, cycle_time_s), linear between.
// The timing designer (timing_design.hpp) makes one; the readers and writers are in
// io/timing_file.hpp.
#include <map>
#include <string>
#include <vector>

namespace gaittrust {

struct TimingTable {
  std::string gait;
  std::string sensor = "head_camera";
  double base_cycles_per_s = 1.0;   // the phase rate outside the slowed stretches
  double max_speed_deg_s = 0.0;     // the head speed limit the warp keeps where trusted
  double cycle_time_s = 1.0;        // one warped cycle; equals knot_time_s.back()
  double trusted_time_share = 0.0;  // share of the cycle's time spent where G > 0
  std::vector<double> knot_phase{0.0, 1.0};
  std::vector<double> knot_time_s{0.0, 1.0};
  std::map<std::string, std::string> user_keys;  // "x-..." keys, as JSON text

  bool operator==(const TimingTable&) const = default;

  // The time from phase 0 to `phase` (wrapped into [0, 1)), in [0, cycle_time_s].
  double time_at(double phase) const;
  // The phase in [0, 1) reached `time_s` seconds after phase 0 (any real time).
  double phase_at(double time_s) const;
  // The phase rate (cycles/s) on the knot segment that starts at or before `phase`.
  double rate_cycles_per_s(double phase) const;
};

// Throws InputError naming `source` and the key when the table breaks formats.md: positive
// finite rates and times, share in [0, 1], at least two knots, both columns strictly increasing,
// first knot (0, 0), last (1, cycle_time_s).
void validate(const TimingTable& table, const std::string& source);

}  // namespace gaittrust
