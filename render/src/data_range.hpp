#pragma once
// The span of some values, for an axis: grown by add(), widened by pad(). Shared by the figures.
#include <algorithm>
#include <cmath>

namespace gaittrust::render {

struct DataRange {
  double lo = INFINITY, hi = -INFINITY;
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  // A little room around the data, and some width for a single value.
  void pad(double fraction) {
    if (!(hi > lo)) {
      lo -= 0.5;
      hi += 0.5;
    }
    const double m = (hi - lo) * fraction;
    lo -= m;
    hi += m;
  }
};

}  // namespace gaittrust::render
