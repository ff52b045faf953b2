#pragma once
// The gait phase as logged by a robot over time; its reader is io/phase_log_file.hpp.
#include <optional>
#include <vector>

namespace gaittrust {

// A phase log (formats.md): `timestamp_s,phase` rows, time stamps strictly increasing, phase in
// [0, 1). Phase between rows: linear interpolation of the unwrapped phase (steps taken the short
// way round, so a row pair 0.95 -> 0.05 advances by 0.1).
struct PhaseLog {
  std::vector<double> timestamp_s;
  std::vector<double> unwrapped_phase;
  // Appends a row at a time after the last: `phase` in cycles (its fraction is used), unwrapped
  // from the previous row the short way round.
  void append(double t, double phase);
  // The phase at t, or none outside the log's time span.
  std::optional<double> phase_at(double t) const;
};

}  // namespace gaittrust
