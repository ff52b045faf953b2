#pragma once
// The paper's Fig. 4 as a plot: head deviation over one cycle, the trusted phases shaded, the
// minima marked with phase and value, the threshold as a draggable line, a draggable phase cursor,
// optionally the angular speed on a right-hand axis, an overlaid second trust table and a recorded
// curve (its mean and its min..max band). Speed samples that are artefacts of the chassis
// (conventions.md 17) are marked at the top edge, and the speed axis is scaled to the others.
#include <gaittrust/curve.hpp>
#include <gaittrust/io/recorded_curve_csv.hpp>
#include <gaittrust/render/plot_widget.hpp>
#include <gaittrust/trust.hpp>

namespace gaittrust::render {

struct DeviationPlotInput {
  const DeviationCurve* curve = nullptr;
  const TrustTable* trust = nullptr;    // shaded
  const TrustTable* overlay = nullptr;  // a loaded table, drawn as a second band row
  const std::vector<CurveMinimum>* minima = nullptr;
  // A curve CSV (`curve --recording`, or a model's): its deviation as a line, and for a recorded
  // one the band from deviation_min_deg to deviation_max_deg.
  const io::CurveCsv* recorded = nullptr;
  bool show_speed = true;
  bool show_threshold = true;  // the rule is a threshold
  // Colours that must contrast with the theme's background (the defaults suit the dark one):
  // the minima's labelled marks, the threshold line and its label, the phase cursor.
  ImU32 minimum_color = IM_COL32(255, 210, 80, 255);
  ImU32 threshold_color = IM_COL32(240, 90, 90, 255);
  ImU32 cursor_color = IM_COL32(250, 250, 250, 200);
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
  // What was drawn (for tests): the speed samples marked as artefacts, the speed axis' top, and
  // the recorded curve's bins.
  int speed_spikes = 0;
  double speed_axis_max_deg_s = 0.0;
  int recorded_bins = 0;
};

// A periodic sampled curve (sample i at phase i / n) at any phase, linearly interpolated: the
// crosshair's readout.
double sample_at_phase(const std::vector<double>& y, double phase);

DeviationPlotChange draw_deviation_plot(const char* id, ImVec2 size, const DeviationPlotInput& in,
                                        DeviationPlotState& state, bool interactive);

// The speed axis' top: 1.1 times the largest speed not flagged (at least 1), so flagged samples
// (flag_speed_spikes) do not flatten the rest.
double speed_axis_max_deg_s(const std::vector<double>& speed_deg_s, const std::vector<char>& flags);

// Phase ranges where a table's G > 0 (sampled tables: runs of positive samples).
std::vector<std::pair<double, double>> trusted_ranges(const TrustTable& table);

}  // namespace gaittrust::render
