#pragma once
// The paper's Fig. 4 as a plot: head deviation over one cycle, the trusted phases shaded, the
// minima marked with phase and value, the threshold as a draggable line, a draggable phase cursor,
// optionally the angular speed on a right-hand axis and an overlaid second trust table.
#include <gaittrust/curve.hpp>
#include <gaittrust/render/plot_widget.hpp>
#include <gaittrust/trust.hpp>

namespace gaittrust::render {

struct DeviationPlotInput {
  const DeviationCurve* curve = nullptr;
  const TrustTable* trust = nullptr;    // shaded
  const TrustTable* overlay = nullptr;  // a loaded table, drawn as a second band row
  const std::vector<CurveMinimum>* minima = nullptr;
  bool show_speed = true;
  bool show_threshold = true;  // the rule is a threshold
};

struct DeviationPlotState {
  double cursor_phase = 0.0;
  double threshold_deg = 0.0;
  PlotView view;  // the part shown; zoomed and panned with the mouse when interactive
};

struct DeviationPlotChange {
  bool threshold = false;
  bool cursor = false;
  bool view = false;
  bool context_menu = false;  // right-clicked: the caller opens its menu
};

// A periodic sampled curve (sample i at phase i / n) at any phase, linearly interpolated: the
// crosshair's readout.
double sample_at_phase(const std::vector<double>& y, double phase);

DeviationPlotChange draw_deviation_plot(const char* id, ImVec2 size, const DeviationPlotInput& in,
                                        DeviationPlotState& state, bool interactive);

// Phase ranges where a table's G > 0 (sampled tables: runs of positive samples).
std::vector<std::pair<double, double>> trusted_ranges(const TrustTable& table);

}  // namespace gaittrust::render
