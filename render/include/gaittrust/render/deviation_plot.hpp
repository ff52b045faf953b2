#pragma once
// The paper's Fig. 4 as a plot: head deviation over one cycle, the trusted phases shaded, the
// minima marked with phase and value, the threshold as a draggable line, a draggable phase cursor,
// optionally the angular speed on a right-hand axis, an overlaid second trust table and a recorded
// curve (its mean and its min..max band). Speed samples that are artefacts of the chassis
// (conventions.md 17) are marked at the top edge, and the speed axis is scaled to the others.
#include <array>
#include <gaittrust/io/recorded_curve_csv.hpp>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/render/plot_widget.hpp>
#include <gaittrust/trust/trust.hpp>

namespace gaittrust::render {

// The plot's series, each an entry of its legend; a click on the entry hides or shows it.
enum class PlotSeries : int {
  deviation,
  speed,
  recorded,
  spikes,
  trusted,
  overlay,
  threshold,
  minima,
  count
};
inline constexpr unsigned series_bit(PlotSeries s) {
  return 1u << static_cast<int>(s);
}
// A short name of a series (probes and tests: "speed", "minima", ...).
const char* series_key(PlotSeries s);

// Colours that must contrast with the theme's background (the defaults suit the dark one):
// the minima's labelled marks, the threshold line and its label, the phase cursor.
struct DeviationPlotColors {
  ImU32 minimum = IM_COL32(255, 210, 80, 255);
  ImU32 threshold = IM_COL32(240, 90, 90, 255);
  ImU32 cursor = IM_COL32(250, 250, 250, 200);
};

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
  DeviationPlotColors colors;
};

struct DeviationPlotState {
  double cursor_phase = 0.0;
  double threshold_deg = 0.0;
  PlotView view;  // the part shown; zoomed and panned with the mouse when interactive
  // series_bit()s of the series hidden from the legend: not drawn; their entries are dimmed
  // when interactive, left out of a figure (it shows what is drawn).
  unsigned hidden = 0;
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
  // The legend entry clicked this frame (interactive only): the caller flips its bit in
  // DeviationPlotState::hidden. PlotSeries::count for none.
  PlotSeries toggled = PlotSeries::count;
  // The legend's entries as drawn, and the labels (the threshold's, the minima's) with the
  // number dropped for want of room.
  int legend_count = 0;
  std::array<PlotSeries, Plot::kMaxLegend> legend_series{};
  std::array<PlotRect, Plot::kMaxLegend> legend_rects{};
  int label_count = 0;
  std::array<PlotRect, Plot::kMaxLabels> label_rects{};
  int labels_dropped = 0;
  PlotRect area{};  // the plot area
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
