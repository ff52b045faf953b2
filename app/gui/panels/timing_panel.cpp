// The Gait timing panel: the timing designer's settings (or the dwell factor), what the timing
// costs against the uniform gait, the warped phase and the head's speed and blur against time
// with the limit line (draggable), and the timing table's export. Every setting is a document
// value edited through the action queue (undoable, in the session, --set timing.KEY=V).
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gaittrust/model/parameter_registry.hpp>
#include <gaittrust/render/plot_widget.hpp>
#include <string>

#include "gui/item_tooltip.hpp"
#include "gui/panels/panels.hpp"
#include "gui/parameter_widgets.hpp"
#include "gui/row_layout.hpp"
#include "gui/ui_theme.hpp"

namespace gaittrust::gui {

namespace {

// Widths in font heights (the px they had at 16 px), so they follow the UI scale.
constexpr float kLabelColumnEm = 5.625f;   // 90 px: where a choice's radio buttons start
constexpr float kFormatComboEm = 6.875f;   // 110 px
constexpr float kExportButtonEm = 4.375f;  // 70 px: room left for the Export button

const ThemeColors& colors(const PanelContext& c) {
  return theme_colors(c.wb.ui.theme);
}

const ParameterDef& def(const char* key) {
  return *find_parameter(key);
}

// Radio buttons for a two-way choice of the registry (timing.mode, .limit, .rate), as an edit.
void choice(PanelContext& c, const char* key, const char* label, const char* first,
            const char* second, const char* first_tip, const char* second_tip) {
  const int now = static_cast<int>(c.wb.doc.value(key));
  int v = now;
  ImGui::TextUnformatted(label);
  ImGui::SameLine(kLabelColumnEm * ImGui::GetFontSize());
  ImGui::PushID(key);
  ImGui::RadioButton(first, &v, 0);
  item_tooltip(first_tip);
  if (!same_line_if_fits(checkbox_width(second))) {
    ImGui::SetCursorPosX(kLabelColumnEm * ImGui::GetFontSize());  // under the first
  }
  ImGui::RadioButton(second, &v, 1);
  item_tooltip(second_tip);
  ImGui::PopID();
  if (v != now) {
    c.actions.push(action::SetValue{key, static_cast<double>(v), c.now_s, ""});
  }
}

void settings_controls(PanelContext& c) {
  const TimingSettings& s = c.wb.doc.timing();
  choice(c, "timing.mode", "timing", "dwell factor", "designed",
         "The phase runs a constant factor slower wherever G > 0",
         "The least slowdown that keeps the head's angular speed within the limit where trusted, "
         "the base rate elsewhere");
  if (s.mode == TimingMode::dwell) {
    parameter_slider(c, def("timing.dwell_factor"));
  } else {
    choice(c, "timing.limit", "limit", "blur (px)", "speed (deg/s)",
           "The limit as motion blur in pixels, V = B / (focal length x exposure)",
           "The limit as the head's angular speed");
    parameter_slider(
        c, def(s.limit == TimingLimitKind::blur_px ? "timing.blur_px" : "timing.max_speed_deg_s"));
  }
  parameter_slider(c, def("timing.exposure_s"));
  parameter_slider(c, def("timing.focal_px"));
  parameter_slider(c, def("timing.camera_rate_hz"));
  choice(c, "timing.rate", "rate", "base", "average", "The gait's rate outside the slowed phases",
         "The average rate: one warped cycle lasts 1 / rate, the locomotion speed kept (the base "
         "rate is found)");
  parameter_slider(c, def(s.rate == TimingRateKind::base ? "timing.cycles_per_s"
                                                         : "timing.average_cycles_per_s"));
}

void summary_lines(PanelContext& c) {
  const TimingModel& m = c.wb.timing;
  if (!m.table()) {
    ImGui::PushStyleColor(ImGuiCol_Text, colors(c).warning_text);
    ImGui::TextWrapped("%s", m.message().c_str());
    ImGui::PopStyleColor();
    return;
  }
  const TimingTable& t = *m.table();
  const TimingSummary& s = m.summary();
  const bool average = c.wb.doc.timing().rate == TimingRateKind::average;
  // Wrapped where the panel is narrow (a large UI scale).
  ImGui::TextWrapped("cycle %.3f s, uniform %.3f s (x%.3f)", t.cycle_time_s, s.uniform_cycle_time_s,
                     t.cycle_time_s / s.uniform_cycle_time_s);
  if (average) {
    ImGui::TextWrapped("base rate %.4g cycles/s (found)", s.base_cycles_per_s);
  }
  ImGui::TextWrapped("time trusted %.1f %%, uniform %.1f %%", 100.0 * t.trusted_time_share,
                     100.0 * c.wb.table.trusted_fraction());
  ImGui::TextWrapped("trusted frames/cycle %.2f, uniform %.2f", s.trusted_frames_per_cycle,
                     s.uniform_trusted_frames_per_cycle);
  ImGui::TextWrapped("worst blur trusted %.2f px, uniform %.2f px", s.worst_blur_px,
                     s.uniform_worst_blur_px);
  if (s.joint_limit_rad_s > 0.0) {
    ImGui::TextWrapped("joints at most %.3g rad/s (the robot's): highest average %.4g cycles/s",
                       s.joint_limit_rad_s, s.highest_average_cycles_per_s);
    item_tooltip(
        "The robot's joint speed limit holds everywhere in the cycle (servo-feasible timing, "
        "docs/conventions.md 21); the joint plot below marks where the warp is at it");
  }
  if (!m.message().empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::TextWrapped("%s", m.message().c_str());
    ImGui::PopStyleColor();
  }
}

void timing_export_controls(PanelContext& c) {
  FieldState& f = c.fields;
  int format = static_cast<int>(f.timing_export_format);
  ImGui::SetNextItemWidth(kFormatComboEm * ImGui::GetFontSize());
  if (ImGui::Combo("##timing_format", &format, "JSON\0CSV\0C++ header\0")) {
    f.timing_export_format = static_cast<io::TimingFileFormat>(format);
    static const char* ext[] = {".json", ".csv", ".hpp"};
    std::string& p = f.timing_export_path;
    const auto dot = p.find_last_of('.');
    p = (dot == std::string::npos ? p : p.substr(0, dot)) + ext[format];
  }
  item_tooltip(
      "The timing table's format (gaittrust.timing/1, docs/formats.md); the path's "
      "extension follows it");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-kExportButtonEm * ImGui::GetFontSize());
  ImGui::InputText("##timing_export", &f.timing_export_path);
  item_tooltip("The file Export writes");
  ImGui::SameLine();
  ImGui::BeginDisabled(!c.wb.timing.table());
  if (ImGui::Button("Export##timing")) {
    c.actions.push(action::ExportTiming{f.timing_export_path, f.timing_export_format});
  }
  ImGui::EndDisabled();
  item_tooltip(c.wb.timing.table()
                   ? "Write the timing table as `gaittrust timing` writes it for this gait, rule "
                     "and settings (atomically)"
                   : "No timing table: the settings above give none (see the message)");
}

// The phase cursor as a vertical line at its time; dragging it scrubs the phase.
void time_cursor(PanelContext& c, render::Plot& plot, const TimingTable& t, const char* id) {
  double x = t.time_at(c.view.phase);
  if (plot.drag_vline(id, &x, colors(c).plot_cursor)) {
    c.view.phase = t.phase_at(std::min(x, std::nextafter(t.cycle_time_s, 0.0)));
  }
}

void phase_plot(PanelContext& c, ImVec2 size) {
  const TimingModel& m = c.wb.timing;
  const TimingTable& t = *m.table();
  render::Plot plot;
  if (!plot.begin("##timing_phase", size, render::PlotAxis{0.0, t.cycle_time_s, "time (s)"},
                  render::PlotAxis{0.0, 1.0, "phase"})) {
    return;
  }
  const ThemeColors& tc = colors(c);
  plot.bands(m.series().trusted_s, tc.plot_trusted);
  // The uniform gait with the same cycle time (the same locomotion speed): a straight line.
  std::vector<double> uniform(m.series().phase.size());
  for (std::size_t k = 0; k < uniform.size(); ++k) {
    uniform[k] = static_cast<double>(k) / static_cast<double>(uniform.size());
  }
  plot.line(uniform, tc.plot_second, 1.5f);
  plot.line(m.series().phase, tc.plot_main, 2.2f);
  time_cursor(c, plot, t, "##phase_cursor");
  plot.end();
}

void speed_plot(PanelContext& c, ImVec2 size) {
  const TimingModel& m = c.wb.timing;
  const TimingTable& t = *m.table();
  const TimingSettings& s = c.wb.doc.timing();
  const TimingSeries& series = m.series();
  const double peak =
      std::max(*std::max_element(series.unwarped_deg_s.begin(), series.unwarped_deg_s.end()),
               m.summary().limit_deg_s);
  const double top = std::max(1.0, peak * 1.1);
  // Blur is speed times E * FX: the right axis is the left one in px.
  const render::PlotAxis blur{0.0, blur_px(top, s.exposure_s, s.focal_px), "blur (px)"};
  render::Plot plot;
  if (!plot.begin("##timing_speed", size, render::PlotAxis{0.0, t.cycle_time_s, "time (s)"},
                  render::PlotAxis{0.0, top, "head speed (deg/s)"}, &blur)) {
    return;
  }
  const ThemeColors& tc = colors(c);
  plot.bands(series.trusted_s, tc.plot_trusted);
  plot.line(series.unwarped_deg_s, tc.plot_second, 1.5f);
  plot.line(series.speed_deg_s, tc.plot_main, 2.2f);
  double limit = m.summary().limit_deg_s;
  char label[96];
  std::snprintf(label, sizeof label, "%s %.1f deg/s, %.2f px",
                s.mode == TimingMode::designed ? "limit" : "worst trusted", limit,
                blur_px(limit, s.exposure_s, s.focal_px));
  if (plot.drag_hline("##limit", &limit, tc.plot_limit, label) && s.mode == TimingMode::designed &&
      limit > 0.0) {
    // Dragging the limit line: the limit in its own unit, to the slider's precision.
    if (s.limit == TimingLimitKind::blur_px) {
      const double px = std::round(blur_px(limit, s.exposure_s, s.focal_px) * 100.0) / 100.0;
      c.actions.push(action::SetValue{"timing.blur_px", std::max(0.01, px), c.now_s, ""});
    } else {
      c.actions.push(action::SetValue{"timing.max_speed_deg_s",
                                      std::max(0.1, std::round(limit * 10.0) / 10.0), c.now_s, ""});
    }
  }
  time_cursor(c, plot, t, "##speed_cursor");
  double hx = 0.0;
  if (plot.hovered_x(&hx)) {
    const int k = std::clamp(static_cast<int>(hx / t.cycle_time_s * TimingModel::kPlotSamples), 0,
                             TimingModel::kPlotSamples - 1);
    char l1[64], l2[64], l3[64];
    std::snprintf(l1, sizeof l1, "time %.3f s, phase %.4f", hx, series.phase[k]);
    std::snprintf(l2, sizeof l2, "head speed %.1f deg/s (%.1f uniform)", series.speed_deg_s[k],
                  series.unwarped_deg_s[k]);
    std::snprintf(l3, sizeof l3, "blur %.2f px",
                  blur_px(series.speed_deg_s[k], s.exposure_s, s.focal_px));
    plot.tooltip({l1, l2, l3});
  }
  plot.end();
}

// The fastest joint's speed against time, with the robot's limit (draggable: the gait's
// robot.max_joint_speed_rad_s) and bands where the warp is at it.
void joint_plot(PanelContext& c, ImVec2 size) {
  const TimingModel& m = c.wb.timing;
  const TimingTable& t = *m.table();
  const TimingSeries& series = m.series();
  if (series.joint_speed_rad_s.empty()) {
    return;
  }
  const double w = m.summary().joint_limit_rad_s;
  const double peak = std::max(
      {*std::max_element(series.unwarped_joint_rad_s.begin(), series.unwarped_joint_rad_s.end()),
       *std::max_element(series.joint_speed_rad_s.begin(), series.joint_speed_rad_s.end()), w});
  render::Plot plot;
  if (!plot.begin("##timing_joint", size, render::PlotAxis{0.0, t.cycle_time_s, "time (s)"},
                  render::PlotAxis{0.0, peak * 1.1, "joint speed (rad/s)"})) {
    return;
  }
  const ThemeColors& tc = colors(c);
  plot.bands(series.at_joint_limit_s, (tc.plot_limit & 0x00FFFFFFu) | (0x50u << 24));
  plot.line(series.unwarped_joint_rad_s, tc.plot_second, 1.5f);
  plot.line(series.joint_speed_rad_s, tc.plot_main, 2.2f);
  double limit = w;
  char label[64];
  std::snprintf(label, sizeof label, "joint limit %.3g rad/s", w);
  if (plot.drag_hline("##joint_limit", &limit, tc.plot_limit, label) && limit > 0.0) {
    c.actions.push(action::SetValue{"robot.max_joint_speed_rad_s",
                                    std::max(0.01, std::round(limit * 100.0) / 100.0), c.now_s,
                                    ""});
  }
  time_cursor(c, plot, t, "##joint_cursor");
  double hx = 0.0;
  if (plot.hovered_x(&hx)) {
    const int k = std::clamp(static_cast<int>(hx / t.cycle_time_s * TimingModel::kPlotSamples), 0,
                             TimingModel::kPlotSamples - 1);
    char l1[64], l2[80];
    std::snprintf(l1, sizeof l1, "time %.3f s, phase %.4f", hx, series.phase[k]);
    std::snprintf(l2, sizeof l2, "fastest joint %.3f rad/s (%.3f uniform)",
                  series.joint_speed_rad_s[k], series.unwarped_joint_rad_s[k]);
    plot.tooltip({l1, l2});
  }
  plot.end();
}

}  // namespace

void timing_panel(PanelContext& c) {
  settings_controls(c);
  ImGui::Separator();
  summary_lines(c);
  timing_export_controls(c);
  if (!c.wb.last_export.empty() && c.wb.last_export == c.fields.timing_export_path) {
    ImGui::TextDisabled("written: %s", c.wb.last_export.c_str());
  }
  if (!c.wb.timing.table()) {
    return;
  }
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  // A third plot, the joints' speed, when the robot has a joint speed limit.
  const bool joints = !c.wb.timing.series().joint_speed_rad_s.empty();
  const float h = std::max(joints ? 100.0f : 120.0f, avail.y / (joints ? 3.0f : 2.0f) - 4.0f);
  phase_plot(c, ImVec2(avail.x, h));
  speed_plot(c, ImVec2(avail.x, h));
  if (joints) {
    joint_plot(c, ImVec2(avail.x, h));
  }
}

}  // namespace gaittrust::gui
