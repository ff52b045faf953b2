#pragma once
// Parameter grids over gait key paths (gait_parameters()), evaluated on all cores.
#include <atomic>
#include <functional>
#include <gaittrust/model/gait.hpp>
#include <memory>
#include <string>
#include <vector>

namespace gaittrust {

struct RobotChain;

struct SweepAxis {
  std::string key;
  double start = 0.0;
  double stop = 0.0;
  int count = 1;
  // Explicit values instead of the even spacing from start to stop (count must be their number):
  // the Python module's numpy grids.
  std::vector<double> values;
  double value(int i) const;
};

// Parses "KEY=START:STOP:COUNT" (KEY a gait parameter's key); throws InputError naming `source`
// (the option).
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
  int threads = 0;  // 0: all cores; else 1..max_sweep_threads()
  // Called now and then from one thread with (done, total); may be empty.
  std::function<void(long long, long long)> progress;
  // The robot (a URDF's chain); null: the built-in chain. Its joint count is then fixed, so
  // robot.joints cannot be varied.
  std::shared_ptr<const RobotChain> robot;
};

// The most worker threads a sweep takes: 4 x the hardware threads (at least 4).
int max_sweep_threads();
// 0 (all cores) or 1..max_sweep_threads(), else InputError(source, "", ...) saying the range.
void check_sweep_threads(long long threads, const std::string& source);

// Row-major over the axes, first axis slowest. Every combination is validated before any work
// starts (InputError names the combination's key and value); a key given twice is an error.
// A worker thread that cannot be started (the system's limit on threads or memory) is an
// InputError too, after the started ones have stopped.
std::vector<SweepRow> run_sweep(const Gait& base, const std::vector<SweepAxis>& axes,
                                const SweepOptions& options);

// The rows are kept in memory until the output is written whole (all or nothing), at about 250
// bytes a combination with the CSV text: 10^7 needs about 2.5 GB. 10^8, the old limit, needed
// about 25 GB and ended in bad_alloc.
inline constexpr long long kMaxSweepCombinations = 10'000'000;

}  // namespace gaittrust
