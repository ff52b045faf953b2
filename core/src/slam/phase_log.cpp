#include <algorithm>
#include <cmath>
#include <gaittrust/slam/phase_log.hpp>
#include <gaittrust/trust/trust.hpp>

namespace gaittrust {

void PhaseLog::append(double t, double phase) {
  const double p = wrap_phase(phase);
  double u = p;
  if (!unwrapped_phase.empty()) {
    const double prev = unwrapped_phase.back();
    double step = p - wrap_phase(prev);
    if (step > 0.5) {
      step -= 1.0;
    }
    if (step <= -0.5) {
      step += 1.0;
    }
    u = prev + step;
  }
  timestamp_s.push_back(t);
  unwrapped_phase.push_back(u);
}

std::optional<double> PhaseLog::phase_at(double t) const {
  // A NaN time compares false with every bound, so it is tested apart.
  if (timestamp_s.empty() || !std::isfinite(t) || t < timestamp_s.front() ||
      t > timestamp_s.back()) {
    return std::nullopt;
  }
  const auto it = std::upper_bound(timestamp_s.begin(), timestamp_s.end(), t);
  double phase = 0.0;
  if (it == timestamp_s.end()) {
    phase = unwrapped_phase.back();
  } else {
    const auto i = static_cast<std::size_t>(it - timestamp_s.begin());
    const double a = timestamp_s[i - 1], b = timestamp_s[i];
    // b - a overflows for stamps of opposite sign near the largest double; their halves cannot.
    const double f =
        std::isfinite(b - a) ? (t - a) / (b - a) : (0.5 * t - 0.5 * a) / (0.5 * b - 0.5 * a);
    phase = unwrapped_phase[i - 1] + f * (unwrapped_phase[i] - unwrapped_phase[i - 1]);
  }
  // A log built in code may hold any numbers; a phase that is not a number is no phase.
  if (!std::isfinite(phase)) {
    return std::nullopt;
  }
  return wrap_phase(phase);
}

}  // namespace gaittrust
