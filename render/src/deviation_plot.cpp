#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gaittrust/model/curve_spikes.hpp>
#include <gaittrust/render/deviation_plot.hpp>

namespace gaittrust::render {

std::vector<std::pair<double, double>> trusted_ranges(const TrustTable& table) {
  std::vector<std::pair<double, double>> out;
  if (table.kind == TrustKind::step) {
    if (table.default_trust > 0.0) {
      // Trusted everywhere but where an interval says 0.
      std::vector<bool> mask(2000);
      for (std::size_t i = 0; i < mask.size(); ++i) {
        mask[i] = table.evaluate((i + 0.5) / mask.size()) > 0.0;
      }
      for (const auto& iv : runs_to_intervals(mask)) {
        out.emplace_back(iv.begin, iv.end == 0.0 ? 1.0 : iv.end);
      }
      return out;
    }
    for (const auto& iv : table.intervals) {
      if (iv.trust > 0.0) {
        out.emplace_back(iv.begin, iv.end);
      }
    }
    return out;
  }
  std::vector<bool> mask(table.samples.size());
  for (std::size_t i = 0; i < mask.size(); ++i) {
    mask[i] = table.samples[i] > 0.0;
  }
  for (const auto& iv : runs_to_intervals(mask)) {
    out.emplace_back(iv.begin, iv.end);
  }
  return out;
}

namespace {

// One colour per series, shared by the series and its legend entry.
constexpr ImU32 kDeviationColor = IM_COL32(90, 170, 255, 255);
constexpr ImU32 kSpeedColor = IM_COL32(150, 150, 160, 200);
constexpr ImU32 kTrustColor = IM_COL32(80, 200, 120, 70);
constexpr ImU32 kOverlayColor = IM_COL32(200, 120, 240, 60);
constexpr ImU32 kRecordedColor = IM_COL32(255, 150, 60, 255);
constexpr ImU32 kRecordedBandColor = IM_COL32(255, 150, 60, 70);
constexpr ImU32 kSpikeColor = IM_COL32(255, 80, 200, 255);

}  // namespace

double sample_at_phase(const std::vector<double>& y, double phase) {
  if (y.empty()) {
    return 0.0;
  }
  const int n = static_cast<int>(y.size());
  const double at = (phase - std::floor(phase)) * n;
  const int i = std::min(static_cast<int>(at), n - 1);
  const double f = at - i;
  return y[i] + (y[(i + 1) % n] - y[i]) * f;
}

double speed_axis_max_deg_s(const std::vector<double>& speed_deg_s,
                            const std::vector<char>& flags) {
  double top = 0.0;
  for (std::size_t i = 0; i < speed_deg_s.size(); ++i) {
    if (i >= flags.size() || !flags[i]) {
      top = std::max(top, speed_deg_s[i]);
    }
  }
  return std::max(1.0, top * 1.1);
}

const char* series_key(PlotSeries s) {
  switch (s) {
    case PlotSeries::deviation:
      return "deviation";
    case PlotSeries::speed:
      return "speed";
    case PlotSeries::recorded:
      return "recorded";
    case PlotSeries::spikes:
      return "spikes";
    case PlotSeries::trusted:
      return "trusted";
    case PlotSeries::overlay:
      return "overlay";
    case PlotSeries::threshold:
      return "threshold";
    case PlotSeries::minima:
      return "minima";
    case PlotSeries::count:
      break;
  }
  return "";
}

namespace {

bool series_shown(const DeviationPlotState& state, PlotSeries s) {
  return (state.hidden & series_bit(s)) == 0;
}

// The deviation axis' top (deg). The axes do not follow what is hidden: a series shown again
// lands where it was.
double deviation_axis_top_deg(const DeviationPlotInput& in) {
  double highest_deg = in.curve->max_deviation_deg();
  if (in.recorded) {
    const auto& r =
        in.recorded->recorded ? in.recorded->deviation_max_deg : in.recorded->curve.deviation_deg;
    for (double v : r) {
      highest_deg = std::max(highest_deg, v);
    }
  }
  return std::max(5.0, std::ceil(std::min(180.0, highest_deg * 1.1) / 5.0) * 5.0);
}

// The angular speed series (empty when not shown), its spikes and the right axis.
struct SpeedSeries {
  bool has_speed = false;  // asked for, and the curve has speeds
  std::vector<double> speed_deg_s;
  std::vector<char> spikes;
  std::vector<double> spike_phases;
  PlotAxis axis{0.0, 1.0, "angular speed (deg/s)"};
};

SpeedSeries speed_series(const DeviationPlotInput& in) {
  const DeviationCurve& c = *in.curve;
  SpeedSeries out;
  if (!in.show_speed || c.angular_speed_rad_cycle.empty()) {
    return out;
  }
  out.has_speed = true;
  out.speed_deg_s.resize(static_cast<std::size_t>(c.samples));
  for (int i = 0; i < c.samples; ++i) {
    out.speed_deg_s[i] = c.angular_speed_deg_s(i);
  }
  out.spikes = flag_speed_spikes(c);
  for (int i = 0; i < c.samples; ++i) {
    if (out.spikes[i]) {
      out.spike_phases.push_back(c.phase(i));
    }
  }
  out.axis.max = speed_axis_max_deg_s(out.speed_deg_s, out.spikes);
  return out;
}

// The legend first: Plot::begin() makes room for it under the x axis. A hidden series keeps its
// entry, dimmed, on screen; a figure leaves it out.
void add_legend(Plot& plot, const DeviationPlotInput& in, const SpeedSeries& sp,
                const DeviationPlotState& state, bool interactive, DeviationPlotChange& change) {
  auto entry = [&](PlotSeries s, const char* name, ImU32 color, LegendMark mark) {
    if (!interactive && !series_shown(state, s)) {
      return;
    }
    if (change.legend_count < Plot::kMaxLegend) {
      change.legend_series[change.legend_count++] = s;
    }
    plot.legend_entry(name, color, mark, !series_shown(state, s), series_key(s));
  };
  entry(PlotSeries::deviation, "head deviation", kDeviationColor, LegendMark::line);
  if (sp.has_speed) {
    entry(PlotSeries::speed, "angular speed (right axis)", kSpeedColor, LegendMark::line);
  }
  if (in.recorded) {
    entry(PlotSeries::recorded, in.recorded->recorded ? "recorded mean, min..max" : "loaded curve",
          kRecordedColor, in.recorded->recorded ? LegendMark::band : LegendMark::line);
  }
  if (!sp.spike_phases.empty()) {
    // Off the speed axis' top by construction: said in the legend, marked at the top edge.
    char name[48];
    std::snprintf(name, sizeof name, "%zu speed sample%s off-scale (axis flips)",
                  sp.spike_phases.size(), sp.spike_phases.size() == 1 ? "" : "s");
    entry(PlotSeries::spikes, name, kSpikeColor, LegendMark::dot);
  }
  if (in.trust) {
    entry(PlotSeries::trusted, "trusted (G > 0)", kTrustColor, LegendMark::band);
  }
  if (in.overlay) {
    entry(PlotSeries::overlay, "overlay table", kOverlayColor, LegendMark::band);
  }
  if (in.show_threshold) {
    entry(PlotSeries::threshold, "threshold", in.colors.threshold, LegendMark::line);
  }
  if (in.minima && !in.minima->empty()) {
    entry(PlotSeries::minima, "local minima", in.colors.minimum, LegendMark::dot);
  }
}

// Bands, lines and spike marks, back to front.
void draw_series(Plot& plot, const DeviationPlotInput& in, const SpeedSeries& sp,
                 const DeviationPlotState& state, DeviationPlotChange& change) {
  auto shown = [&](PlotSeries s) { return series_shown(state, s); };
  if (in.trust && shown(PlotSeries::trusted)) {
    plot.bands(trusted_ranges(*in.trust), kTrustColor);
  }
  if (in.overlay && shown(PlotSeries::overlay)) {
    plot.bands(trusted_ranges(*in.overlay), kOverlayColor);
  }
  if (!sp.speed_deg_s.empty() && shown(PlotSeries::speed)) {
    plot.line(sp.speed_deg_s, kSpeedColor, 1.0f, 1);
  }
  if (in.recorded && shown(PlotSeries::recorded)) {
    if (in.recorded->recorded) {
      plot.fill_between(in.recorded->deviation_min_deg, in.recorded->deviation_max_deg,
                        kRecordedBandColor);
    }
    plot.line(in.recorded->curve.deviation_deg, kRecordedColor, 2.0f);
    change.recorded_bins = in.recorded->curve.samples;
  }
  if (shown(PlotSeries::deviation)) {
    plot.line(in.curve->deviation_deg, kDeviationColor, 2.0f);
  }
  if (!sp.spike_phases.empty() && shown(PlotSeries::spikes)) {
    plot.top_marks(sp.spike_phases, kSpikeColor);
    change.speed_spikes = static_cast<int>(sp.spike_phases.size());
  }
}

// The threshold's label before the minima's: theirs are laid out around it.
void draw_threshold_and_minima(Plot& plot, const DeviationPlotInput& in, DeviationPlotState& state,
                               bool interactive, DeviationPlotChange& change) {
  if (in.show_threshold && series_shown(state, PlotSeries::threshold)) {
    char label[64];
    std::snprintf(label, sizeof label, "threshold %.2f deg", state.threshold_deg);
    if (interactive) {
      change.threshold =
          plot.drag_hline("##threshold", &state.threshold_deg, in.colors.threshold, label);
    } else {
      double t = state.threshold_deg;
      plot.drag_hline("##threshold", &t, in.colors.threshold, label);
    }
  }
  if (in.minima && series_shown(state, PlotSeries::minima)) {
    for (const auto& m : *in.minima) {
      plot.keep_clear(m.phase, m.deviation_deg);
    }
    char label[64];
    for (const auto& m : *in.minima) {
      std::snprintf(label, sizeof label, "%.4f, %.2f deg", m.phase, m.deviation_deg);
      plot.marker(m.phase, m.deviation_deg, in.colors.minimum, label);
    }
  }
}

// The readout at the hovered phase itself, between samples: the curve as drawn.
void hover_readout(Plot& plot, const DeviationPlotInput& in, const SpeedSeries& sp,
                   const DeviationPlotState& state, double hx) {
  const DeviationCurve& c = *in.curve;
  const double dev = sample_at_phase(c.deviation_deg, hx);
  plot.crosshair();
  if (series_shown(state, PlotSeries::deviation)) {
    plot.point(hx, dev, kDeviationColor);
  }
  char l1[64], l2[64], l3[64];
  std::snprintf(l1, sizeof l1, "phase %.4f", hx);
  std::snprintf(l2, sizeof l2, "deviation %.3f deg", dev);
  std::vector<std::string> lines = {l1, l2};
  if (!c.angular_speed_rad_cycle.empty()) {
    const int i0 = std::min(static_cast<int>(hx * c.samples), c.samples - 1);
    const double f = hx * c.samples - i0;
    const double w0 = c.angular_speed_deg_s(i0), w1 = c.angular_speed_deg_s((i0 + 1) % c.samples);
    std::snprintf(l3, sizeof l3, "angular speed %.1f deg/s%s", w0 + (w1 - w0) * f,
                  !sp.spikes.empty() && sp.spikes[i0] ? " (artefact: chassis axis flip)" : "");
    lines.emplace_back(l3);
  }
  if (in.recorded) {
    const io::CurveCsv& r = *in.recorded;
    const int k = std::clamp(static_cast<int>(hx * r.curve.samples), 0, r.curve.samples - 1);
    if (r.recorded) {
      std::snprintf(l3, sizeof l3, "recorded %.3f deg (%.3f .. %.3f)", r.curve.deviation_deg[k],
                    r.deviation_min_deg[k], r.deviation_max_deg[k]);
    } else {
      std::snprintf(l3, sizeof l3, "loaded curve %.3f deg", r.curve.deviation_deg[k]);
    }
    lines.emplace_back(l3);
  }
  if (in.trust) {
    std::snprintf(l3, sizeof l3, "G = %.3g", in.trust->evaluate(hx));
    lines.emplace_back(l3);
  }
  plot.tooltip(lines);
}

}  // namespace

DeviationPlotChange draw_deviation_plot(const char* id, ImVec2 size, const DeviationPlotInput& in,
                                        DeviationPlotState& state, bool interactive) {
  DeviationPlotChange change;
  const double top = deviation_axis_top_deg(in);
  const SpeedSeries sp = speed_series(in);
  Plot plot;
  add_legend(plot, in, sp, state, interactive, change);
  if (!plot.begin(id, size, PlotAxis{0.0, 1.0, "gait phase"},
                  PlotAxis{0.0, top, "head deviation (deg)"},
                  sp.speed_deg_s.empty() ? nullptr : &sp.axis, &state.view)) {
    change.legend_count = 0;
    return change;
  }
  change.area = plot.area();
  change.speed_axis_max_deg_s = sp.speed_deg_s.empty() ? 0.0 : sp.axis.max;
  draw_series(plot, in, sp, state, change);
  draw_threshold_and_minima(plot, in, state, interactive, change);
  change.label_count = plot.label_count();
  for (int i = 0; i < change.label_count; ++i) {
    change.label_rects[i] = plot.label_rect(i);
  }
  change.labels_dropped = plot.labels_dropped();
  double cursor = state.cursor_phase;
  const bool moved = plot.drag_vline("##cursor", &cursor, in.colors.cursor);
  if (interactive && moved) {
    state.cursor_phase = std::min(cursor, std::nextafter(1.0, 0.0));
    change.cursor = true;
  }
  double hx = 0.0;
  if (interactive && plot.hovered_x(&hx)) {
    hover_readout(plot, in, sp, state, hx);
  }
  if (interactive) {
    const PlotGestures g = plot.gestures(state.view);
    change.view = g.view_changed;
    change.context_menu = g.context_menu;
  }
  plot.end();
  for (int i = 0; i < change.legend_count; ++i) {
    change.legend_rects[i] = plot.legend_rect(i);
  }
  if (interactive && plot.legend_clicked() >= 0 && plot.legend_clicked() < change.legend_count) {
    change.toggled = change.legend_series[plot.legend_clicked()];
  }
  return change;
}

}  // namespace gaittrust::render
