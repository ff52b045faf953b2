#pragma once
// The colour legend of a 3D view: a vertical colour bar of the map the markers are coloured with
// (colormap.hpp: phase cyclic, trust grey to green, error viridis), its range with round ticks,
// a title, and optionally the data's own minimum and maximum under the bar. Drawn in the view's
// top-right corner on a translucent backdrop. No heap allocation: a frame stays cheap.
#include <imgui.h>

#include <array>
#include <cstddef>

namespace gaittrust::render {

enum class LegendMap { phase, trust, error };

struct ColourLegend {
  LegendMap map = LegendMap::phase;
  const char* title = "phase";  // with its unit, e.g. "error (m)"
  double lo = 0.0, hi = 1.0;    // the values at the bottom and the top of the bar
  bool data_range = false;      // when true, "min .. max" of the data is written under the bar
  double data_min = 0.0, data_max = 0.0;
};

// The colour of `value` on the legend's map (the same colour the markers get).
ImU32 legend_color(const ColourLegend& legend, double value);

// Round ticks (1, 2 or 5 times a power of ten apart) within [lo, hi], at most max_ticks, each
// with its label written to the decimals the spacing needs ("0", "0.5", "0.25", "0.01").
struct LegendTick {
  double value = 0.0;
  char label[16] = {};
};
struct LegendTicks {
  std::array<LegendTick, 12> ticks;
  std::size_t count = 0;
};
LegendTicks legend_ticks(double lo, double hi, std::size_t max_ticks = 5);

// "0.0012 .. 0.0347 m": the data's range with three significant digits.
void format_data_range(double lo, double hi, const char* unit, char* out, std::size_t size);

// Draws the legend into the top-right corner of the region [min, max]. Needs an ImGui frame.
void draw_colour_legend(ImDrawList* dl, const ColourLegend& legend, ImVec2 min, ImVec2 max);

}  // namespace gaittrust::render
