#pragma once
// Parameter grids over gait key paths, evaluated on all cores.
#include <atomic>
#include <functional>
#include <gaittrust/gait.hpp>
#include <string>
#include <vector>

namespace gaittrust {

// Sets a numeric gait value by its gait-file key path ("lateral.amplitude_rad", "robot.joints",
// "dorsal.spatial_freq_cycles", ...). Throws InputError (source = `source`) on an unknown key or a
// non-integer value for an integer key; does not check ranges (validate() does).
void set_gait_value(Gait& gait, const std::string& key_path, double value,
                    const std::string& source);
double get_gait_value(const Gait& gait, const std::string& key_path, const std::string& source);
// Every key path that set_gait_value accepts.
const std::vector<std::string>& gait_value_keys();

struct SweepAxis {
  std::string key;
  double start = 0.0;
  double stop = 0.0;
  int count = 1;
  double value(int i) const;
};

// Parses "KEY=START:STOP:COUNT"; throws InputError naming `source` (the option).
SweepAxis parse_sweep_axis(const std::string& text, const std::string& source);

struct SweepRow {
  std::vector<double> values;  // one per axis
  double max_deviation_deg = 0.0;
  double min_deviation_deg = 0.0;
  double trusted_fraction = 0.0;
};

struct SweepOptions {
  double threshold_deg = 0.0;
  int samples = 1000;
  int threads = 0;  // 0: all cores
  // Called now and then from one thread with (done, total); may be empty.
  std::function<void(long long, long long)> progress;
};

// Row-major over the axes, first axis slowest. Every combination is validated before any work
// starts (InputError names the combination's key and value).
std::vector<SweepRow> run_sweep(const Gait& base, const std::vector<SweepAxis>& axes,
                                const SweepOptions& options);

inline constexpr long long kMaxSweepCombinations = 100'000'000;

}  // namespace gaittrust
