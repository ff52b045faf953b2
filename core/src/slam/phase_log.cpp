#include <algorithm>
#include <gaittrust/slam/phase_log.hpp>
#include <gaittrust/trust.hpp>

namespace gaittrust {

std::optional<double> PhaseLog::phase_at(double t) const {
  if (timestamp_s.empty() || t < timestamp_s.front() || t > timestamp_s.back()) {
    return std::nullopt;
  }
  const auto it = std::upper_bound(timestamp_s.begin(), timestamp_s.end(), t);
  if (it == timestamp_s.end()) {
    return wrap_phase(unwrapped_phase.back());
  }
  const auto i = static_cast<std::size_t>(it - timestamp_s.begin());
  const double f = (t - timestamp_s[i - 1]) / (timestamp_s[i] - timestamp_s[i - 1]);
  return wrap_phase(unwrapped_phase[i - 1] + f * (unwrapped_phase[i] - unwrapped_phase[i - 1]));
}

}  // namespace gaittrust
