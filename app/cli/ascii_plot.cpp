#include "cli/ascii_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace gaittrust::cli {

std::string ascii_plot(const DeviationCurve& curve, const TrustTable& trust, int width,
                       int height) {
  const double hi = curve.max_deviation_deg();
  const double lo = std::min(0.0, curve.min_deviation_deg());
  const double span = hi > lo ? hi - lo : 1.0;
  std::vector<std::string> grid(static_cast<std::size_t>(height), std::string(width, ' '));
  for (int c = 0; c < width; ++c) {
    // Each column shows the range of its samples, so narrow minima are not lost.
    const int s0 = c * curve.samples / width,
              s1 = std::max(s0 + 1, (c + 1) * curve.samples / width);
    double cmin = curve.deviation_deg[s0], cmax = cmin;
    for (int s = s0; s < s1; ++s) {
      cmin = std::min(cmin, curve.deviation_deg[s]);
      cmax = std::max(cmax, curve.deviation_deg[s]);
    }
    auto row = [&](double v) {
      return std::clamp(static_cast<int>(std::lround((hi - v) / span * (height - 1))), 0,
                        height - 1);
    };
    for (int r = row(cmax); r <= row(cmin); ++r) {
      grid[r][c] = '*';
    }
  }
  std::string out;
  char label[32];
  for (int r = 0; r < height; ++r) {
    const double v = hi - span * r / (height - 1);
    std::snprintf(label, sizeof label, "%7.2f |", v);
    out += label + grid[r] + "\n";
  }
  out += "  (deg) +" + std::string(width, '-') + "\n";
  std::string marks(width, ' ');
  for (int c = 0; c < width; ++c) {
    // Marked when any sample of the column is trusted (a 0.01-wide window is narrower than a
    // column).
    const int s0 = c * curve.samples / width,
              s1 = std::max(s0 + 1, (c + 1) * curve.samples / width);
    for (int s = s0; s < s1; ++s) {
      if (trust.evaluate(curve.phase(s)) > 0.0) {
        marks[c] = '#';
      }
    }
  }
  out += "trusted  " + marks + "\n";
  std::string axis(width + 9, ' ');
  for (int k = 0; k <= 4; ++k) {
    std::snprintf(label, sizeof label, "%.2f", k / 4.0);
    const int pos = 9 + k * (width - 1) / 4 - (k == 4 ? 3 : 0);
    axis.replace(pos, 4, label);
  }
  out += axis + "  phase\n";
  return out;
}

}  // namespace gaittrust::cli
