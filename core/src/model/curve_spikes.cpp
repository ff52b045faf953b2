#include <algorithm>
#include <cmath>
#include <gaittrust/model/curve_spikes.hpp>
#include <numbers>

namespace gaittrust {

int spike_window_half_width(int samples) {
  return std::max(2, (samples + 99) / 100);
}

std::vector<char> flag_speed_spikes(const std::vector<double>& speed_rad_cycle) {
  const int s = static_cast<int>(speed_rad_cycle.size());
  std::vector<char> flags(static_cast<std::size_t>(s), 0);
  if (s < kMinSamples) {
    return flags;
  }
  // A step of the curve turns speed / S rad; compare in rad per cycle.
  const double min_speed = kSpikeMinStepDeg * std::numbers::pi / 180.0 * s;
  const int w = std::min(spike_window_half_width(s), (s - 1) / 2);
  std::vector<double> around;
  around.reserve(static_cast<std::size_t>(2 * w));
  for (int i = 0; i < s; ++i) {
    const double v = speed_rad_cycle[static_cast<std::size_t>(i)];
    if (!(v > min_speed)) {
      continue;  // the common case: only unresolvable steps pay for a median
    }
    around.clear();
    for (int k = 1; k <= w; ++k) {
      around.push_back(speed_rad_cycle[static_cast<std::size_t>((i + s - k) % s)]);
      around.push_back(speed_rad_cycle[static_cast<std::size_t>((i + k) % s)]);
    }
    // The upper median of the 2w neighbours, the sample itself left out: a run of two spikes
    // cannot lift it, and at the edge of a fast stretch half the window is that stretch.
    auto mid = around.begin() + w;
    std::nth_element(around.begin(), mid, around.end());
    flags[static_cast<std::size_t>(i)] = v >= kSpikeLocalRatio * *mid ? 1 : 0;
  }
  return flags;
}

std::vector<char> flag_speed_spikes(const DeviationCurve& curve) {
  if (curve.angular_speed_rad_cycle.empty()) {
    return {};
  }
  return flag_speed_spikes(curve.angular_speed_rad_cycle);
}

}  // namespace gaittrust
