#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <gaittrust/render/deviation_plot.hpp>
#include <string>

#include "gui/item_tooltip.hpp"
#include "gui/panels/panels.hpp"
#include "gui/parameter_widgets.hpp"
#include "gui/row_layout.hpp"
#include "gui/ui_theme.hpp"

namespace gaittrust::gui {

namespace {

// What the robot did against what the gait tells it: the ranges over the joints, each joint in
// the tooltip, and the fitted gait one click away.
void joint_log_readout_line(PanelContext& c) {
  const Workbench& wb = c.wb;
  if (wb.joint_log_computing()) {
    ImGui::TextUnformatted(("joint log " + wb.joint_log_path + ": fitting...").c_str());
    return;
  }
  if (!wb.joint_log) {
    return;
  }
  const JointLogReadout& r = *wb.joint_log;
  ImGui::Text("joint log: amplitude ratio %.3f .. %.3f, lag %.3f .. %.3f s%s", r.ratio_min,
              r.ratio_max, r.lag_min_s, r.lag_max_s, r.command_timed ? "" : " (relative)");
  std::string joints =
      r.path + " against the gait's command (gait fit --against):\njoint  ratio  lag_s";
  for (const JointFit& j : r.fit.joints) {
    char line[64];
    std::snprintf(line, sizeof line, "\n%5d  %5.3f  %6.3f", j.index,
                  j.amplitude_ratio.value_or(0.0), j.lag_s.value_or(0.0));
    joints += line;
  }
  item_tooltip(joints);
  const char* use = "Use fitted gait";
  same_line_if_fits(button_width(use));
  if (ImGui::SmallButton(use)) {
    c.actions.push(action::UseFittedGait{});
  }
  item_tooltip("Replaces the gait by the one fitted to the log (one undo step: Ctrl+Z restores)");
  const char* clear = "clear joint log";
  same_line_if_fits(button_width(clear));
  if (ImGui::SmallButton(clear)) {
    c.actions.push(action::ClearJointLog{});
  }
  item_tooltip("Forget the joint log and its measured curve");
}

}  // namespace

void deviation_panel(PanelContext& c) {
  const Workbench& wb = c.wb;
  ViewState& view = c.view;
  if (ImGui::Button(view.playing ? "Pause" : "Play")) {
    view.playing = !view.playing;
  }
  item_tooltip("Animate the phase cursor and the 3D view through the cycle (Space)");
  const float speed_w = 8.75f * ImGui::GetFontSize();  // 140 px at 16 px
  same_line_if_fits(speed_w);
  ImGui::SetNextItemWidth(speed_w);
  const double slow = 0.05, fast = 2.0;
  ImGui::SliderScalar("##speed", ImGuiDataType_Double, &view.play_speed, &slow, &fast,
                      "speed %.2fx");
  item_tooltip("Playback speed, a fraction of the gait's own rate (Ctrl+click to type)");
  same_line_if_fits(checkbox_width("follow the gait timing"));
  ImGui::Checkbox("follow the gait timing", &view.dwell_playback);
  item_tooltip(
      "Play on the Gait timing tab's timing: one cycle lasts its cycle time over the "
      "speed");
  same_line_if_fits(checkbox_width("angular speed"));
  ImGui::Checkbox("angular speed", &view.show_speed);
  item_tooltip("The head's angular speed (grey, right axis, deg/s)");
  if (wb.recorded_curve) {
    const char* clear = "clear recorded curve";
    same_line_if_fits(button_width(clear));
    if (ImGui::SmallButton(clear)) {
      c.actions.push(action::ClearRecordedCurve{});
    }
    item_tooltip("Remove the recorded curve " + wb.recorded_curve_path + " from the plot");
  }
  joint_log_readout_line(c);
  render::DeviationPlotInput in;
  in.curve = &wb.curve;
  in.trust = &wb.table;
  in.overlay = wb.overlay ? &*wb.overlay : nullptr;
  in.minima = &wb.minima;
  in.recorded = wb.recorded_curve ? &*wb.recorded_curve : nullptr;
  in.show_speed = view.show_speed;
  const ThemeColors& colors = theme_colors(wb.ui.theme);
  in.colors = {colors.plot_label, colors.plot_limit, colors.plot_cursor};
  in.show_threshold = wb.doc.rule().kind == TrustRuleKind::threshold;
  c.drawn.plot_revision = wb.computed_revision();
  c.drawn.plot_max_deviation_deg = wb.curve.max_deviation_deg();
  render::DeviationPlotState state{view.phase, wb.doc.rule().threshold_deg, view.plot,
                                   view.plot_hidden};
  const auto change =
      render::draw_deviation_plot("##deviation", ImGui::GetContentRegionAvail(), in, state, true);
  for (int i = 0; i < change.legend_count; ++i) {
    // Where each legend entry is, for the tests and the probe: "plot legend speed", ...
    const render::PlotRect& r = change.legend_rects[i];
    c.drawn.items[std::string("plot legend ") + render::series_key(change.legend_series[i])] = {
        r.min.x, r.min.y, r.max.x, r.max.y};
  }
  if (change.toggled != render::PlotSeries::count) {
    // Hiding a series is the view's: no action, no undo step, nothing unsaved.
    view.plot_hidden ^= render::series_bit(change.toggled);
  }
  c.drawn.plot_speed_spikes = change.speed_spikes;
  c.drawn.plot_speed_axis_max_deg_s = change.speed_axis_max_deg_s;
  c.drawn.plot_recorded_bins = change.recorded_bins;
  note_item(c, "deviation plot");  // the plot area: the last item the plot submits
  view.plot = state.view;          // zoom and pan are the panel's, never the document's
  if (change.context_menu) {
    ImGui::OpenPopup("##plot menu");
  }
  if (ImGui::BeginPopup("##plot menu")) {
    // What is shown: the visible phase range, asked for a file, exported by an action.
    if (ImGui::MenuItem("Export PNG...")) {
      c.actions.push(action::ChooseFile{FilePurpose::export_plot_png});
    }
    note_item(c, "Export PNG...");
    item_tooltip("The plot as shown (the zoomed phase range) as a PNG figure");
    if (ImGui::MenuItem("Export CSV...")) {
      c.actions.push(action::ChooseFile{FilePurpose::export_plot_csv});
    }
    note_item(c, "Export CSV...");
    item_tooltip("The curve CSV's rows whose phase is in view (phase, deviation, speed)");
    if (ImGui::MenuItem("Full range", nullptr, false, !view.plot.full())) {
      view.plot = render::PlotView{};
    }
    item_tooltip("Show the whole cycle again (or double-click the plot)");
    ImGui::EndPopup();
  }
  if (change.cursor) {
    view.phase = state.cursor_phase;
  }
  const ParameterDef* threshold = sole_parameter_of(TrustRuleKind::threshold);
  if (change.threshold && threshold) {
    // Dragging the threshold line: hundredths of a degree, as the slider shows them.
    c.actions.push(action::SetValue{std::string(threshold->key),
                                    std::round(state.threshold_deg * 100.0) / 100.0, c.now_s, ""});
  }
}

}  // namespace gaittrust::gui
