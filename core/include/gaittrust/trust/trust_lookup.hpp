#ifndef GAITTRUST_TRUST_LOOKUP_HPP
#define GAITTRUST_TRUST_LOOKUP_HPP
// Dependency-free lookup of a trust table G(phase), for robot controllers. C++11 or later, no
// allocation, no I/O, no other header. `gaittrust trust --format cpp` emits a header that
// contains this code and the table as constexpr arrays.
#include <cstddef>

namespace gaittrust {
namespace lookup {

struct StepInterval {
  double begin;  // half-open [begin, end); begin > end wraps through phase 0; [0, 1) is 0, 1
  double end;
  double trust;
};

// Any real phase into [0, 1).
inline double wrap_phase(double phase) {
  double f = phase - static_cast<double>(static_cast<long long>(phase));
  if (f < 0.0) f += 1.0;
  if (f >= 1.0) f = 0.0;
  return f;
}

inline double step_trust(const StepInterval* intervals, std::size_t count, double default_trust,
                         double phase) {
  const double p = wrap_phase(phase);
  for (std::size_t i = 0; i < count; ++i) {
    const StepInterval& iv = intervals[i];
    const bool inside =
        iv.begin <= iv.end ? (p >= iv.begin && p < iv.end) : (p >= iv.begin || p < iv.end);
    if (inside) return iv.trust;
  }
  return default_trust;
}

// Samples at phi_i = i / count, linear interpolation, periodic.
inline double sampled_trust(const double* samples, std::size_t count, double phase) {
  if (count == 0) return 0.0;
  const double x = wrap_phase(phase) * static_cast<double>(count);
  std::size_t i = static_cast<std::size_t>(x);
  if (i >= count) i = count - 1;
  const double f = x - static_cast<double>(i);
  const std::size_t next = (i + 1 == count) ? 0 : i + 1;
  return (1.0 - f) * samples[i] + f * samples[next];
}

}  // namespace lookup
}  // namespace gaittrust

#endif  // GAITTRUST_TRUST_LOOKUP_HPP
