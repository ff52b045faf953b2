#ifndef GAITTRUST_TIMING_LOOKUP_HPP
#define GAITTRUST_TIMING_LOOKUP_HPP
// Dependency-free lookup of a gait timing table, for robot controllers: one cycle's phase <-> time
// warp as knots (phase[k], time_s[k]), strictly increasing from (0, 0) to (1, cycle time),
// linear between knots. C++11 or later, no allocation, no I/O. `gaittrust timing --format cpp`
// emits a header that contains this code and the knots as constexpr arrays; the library's
// TimingTable evaluates through the same functions, so both give the same doubles.
#include <cmath>
#include <cstddef>

namespace gaittrust {
namespace timing_lookup {

// The segment [values[k], values[k + 1]] holding x: the last k < count - 1 with values[k] <= x
// (0 when x is below values[0]). values strictly increasing, count >= 2.
inline std::size_t segment(const double* values, std::size_t count, double x) {
  std::size_t lo = 0;
  std::size_t hi = count - 1;
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (values[mid] <= x) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return lo;
}

// The time from phase 0 to `phase` (any real number of cycles, wrapped into [0, 1)), in
// [0, cycle time].
inline double time_at(const double* phase, const double* time_s, std::size_t count,
                      double phase_cycles) {
  double p = phase_cycles - std::floor(phase_cycles);
  if (p >= 1.0) p = 0.0;
  const std::size_t k = segment(phase, count, p);
  return time_s[k] + (p - phase[k]) * (time_s[k + 1] - time_s[k]) / (phase[k + 1] - phase[k]);
}

// The phase in [0, 1) reached `t` seconds after phase 0 (any real time: the warp repeats every
// cycle).
inline double phase_at(const double* phase, const double* time_s, std::size_t count, double t) {
  const double cycle_s = time_s[count - 1];
  double tau = t - std::floor(t / cycle_s) * cycle_s;
  if (tau < 0.0 || tau >= cycle_s) tau = 0.0;
  const std::size_t k = segment(time_s, count, tau);
  const double p =
      phase[k] + (tau - time_s[k]) * (phase[k + 1] - phase[k]) / (time_s[k + 1] - time_s[k]);
  return p < 1.0 ? p : 0.0;
}

}  // namespace timing_lookup
}  // namespace gaittrust

#endif  // GAITTRUST_TIMING_LOOKUP_HPP
