#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gaittrust/curve_spikes.hpp>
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

DeviationPlotChange draw_deviation_plot(const char* id, ImVec2 size, const DeviationPlotInput& in,
                                        DeviationPlotState& state, bool interactive) {
  DeviationPlotChange change;
  const DeviationCurve& c = *in.curve;
  double highest_deg = c.max_deviation_deg();
  if (in.recorded) {
    const auto& r =
        in.recorded->recorded ? in.recorded->deviation_max_deg : in.recorded->curve.deviation_deg;
    for (double v : r) {
      highest_deg = std::max(highest_deg, v);
    }
  }
  const double top = std::max(5.0, std::ceil(std::min(180.0, highest_deg * 1.1) / 5.0) * 5.0);
  std::vector<double> speed;
  std::vector<char> spikes;
  std::vector<double> spike_phases;
  PlotAxis y2{0.0, 1.0, "angular speed (deg/s)"};
  if (in.show_speed && !c.angular_speed_rad_cycle.empty()) {
    speed.resize(static_cast<std::size_t>(c.samples));
    for (int i = 0; i < c.samples; ++i) {
      speed[i] = c.angular_speed_deg_s(i);
    }
    spikes = flag_speed_spikes(c);
    for (int i = 0; i < c.samples; ++i) {
      if (spikes[i]) {
        spike_phases.push_back(c.phase(i));
      }
    }
    y2.max = speed_axis_max_deg_s(speed, spikes);
  }
  Plot plot;
  if (!plot.begin(id, size, PlotAxis{0.0, 1.0, "gait phase"},
                  PlotAxis{0.0, top, "head deviation (deg)"}, speed.empty() ? nullptr : &y2,
                  &state.view)) {
    return change;
  }
  change.speed_axis_max_deg_s = speed.empty() ? 0.0 : y2.max;
  plot.legend_entry("head deviation", kDeviationColor);
  if (!speed.empty()) {
    plot.legend_entry("angular speed (right axis)", kSpeedColor);
  }
  if (in.recorded) {
    plot.legend_entry(in.recorded->recorded ? "recorded mean, min..max" : "loaded curve",
                      kRecordedColor, in.recorded->recorded ? LegendMark::band : LegendMark::line);
  }
  if (!spike_phases.empty()) {
    // Off the speed axis' top by construction: said in the legend, marked at the top edge.
    char name[48];
    std::snprintf(name, sizeof name, "%zu speed sample%s off-scale (axis flips)",
                  spike_phases.size(), spike_phases.size() == 1 ? "" : "s");
    plot.legend_entry(name, kSpikeColor, LegendMark::dot);
  }
  if (in.trust) {
    plot.bands(trusted_ranges(*in.trust), kTrustColor);
    plot.legend_entry("trusted (G > 0)", kTrustColor, LegendMark::band);
  }
  if (in.overlay) {
    plot.bands(trusted_ranges(*in.overlay), kOverlayColor);
    plot.legend_entry("overlay table", kOverlayColor, LegendMark::band);
  }
  if (in.show_threshold) {
    plot.legend_entry("threshold", in.threshold_color);
  }
  if (in.minima && !in.minima->empty()) {
    plot.legend_entry("local minima", in.minimum_color, LegendMark::dot);
  }
  if (!speed.empty()) {
    plot.line(speed, kSpeedColor, 1.0f, 1);
  }
  if (in.recorded) {
    if (in.recorded->recorded) {
      plot.fill_between(in.recorded->deviation_min_deg, in.recorded->deviation_max_deg,
                        kRecordedBandColor);
    }
    plot.line(in.recorded->curve.deviation_deg, kRecordedColor, 2.0f);
    change.recorded_bins = in.recorded->curve.samples;
  }
  plot.line(c.deviation_deg, kDeviationColor, 2.0f);
  if (!spike_phases.empty()) {
    plot.top_marks(spike_phases, kSpikeColor);
    change.speed_spikes = static_cast<int>(spike_phases.size());
  }
  if (in.minima) {
    char label[64];
    for (const auto& m : *in.minima) {
      std::snprintf(label, sizeof label, "%.4f, %.2f deg", m.phase, m.deviation_deg);
      plot.marker(m.phase, m.deviation_deg, in.minimum_color, label);
    }
  }
  if (in.show_threshold) {
    char label[64];
    std::snprintf(label, sizeof label, "threshold %.2f deg", state.threshold_deg);
    if (interactive) {
      change.threshold =
          plot.drag_hline("##threshold", &state.threshold_deg, in.threshold_color, label);
    } else {
      double t = state.threshold_deg;
      plot.drag_hline("##threshold", &t, in.threshold_color, label);
    }
  }
  double cursor = state.cursor_phase;
  const bool moved = plot.drag_vline("##cursor", &cursor, in.cursor_color);
  if (interactive && moved) {
    state.cursor_phase = std::min(cursor, std::nextafter(1.0, 0.0));
    change.cursor = true;
  }
  double hx = 0.0;
  if (interactive && plot.hovered_x(&hx)) {
    // The readout at the hovered phase itself, between samples: the curve as drawn.
    const double dev = sample_at_phase(c.deviation_deg, hx);
    plot.crosshair();
    plot.point(hx, dev, kDeviationColor);
    char l1[64], l2[64], l3[64];
    std::snprintf(l1, sizeof l1, "phase %.4f", hx);
    std::snprintf(l2, sizeof l2, "deviation %.3f deg", dev);
    std::vector<std::string> lines = {l1, l2};
    if (!c.angular_speed_rad_cycle.empty()) {
      const int i0 = std::min(static_cast<int>(hx * c.samples), c.samples - 1);
      const double f = hx * c.samples - i0;
      const double w0 = c.angular_speed_deg_s(i0), w1 = c.angular_speed_deg_s((i0 + 1) % c.samples);
      std::snprintf(l3, sizeof l3, "angular speed %.1f deg/s%s", w0 + (w1 - w0) * f,
                    !spikes.empty() && spikes[i0] ? " (artefact: chassis axis flip)" : "");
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
  if (interactive) {
    const PlotGestures g = plot.gestures(state.view);
    change.view = g.view_changed;
    change.context_menu = g.context_menu;
  }
  plot.end();
  return change;
}

}  // namespace gaittrust::render
