#include "gui/panels/replay_panel.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gaittrust/render/pose_graph_view.hpp>
#include <initializer_list>
#include <limits>

#include "gui/item_tooltip.hpp"
#include "gui/row_layout.hpp"

namespace gaittrust::gui {

namespace {

// The legend of the markers' colours. Errors are mapped from 0 to the largest error of the two
// drawn sides (as the model colours them: the optimised ones when shown); the data's own
// smallest and largest error are written under the bar.
render::ColourLegend marker_legend(const ReplayModel& m, ReplayColoring coloring) {
  render::ColourLegend legend;
  if (coloring == ReplayColoring::trust) {
    legend.map = render::LegendMap::trust;
    legend.title = "trust G";
  } else if (coloring == ReplayColoring::error) {
    legend.map = render::LegendMap::error;
    legend.title = "ATE error (m)";
    const Replay& r = m.replay();
    const bool opt = m.showing_optimized();
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const ReplaySide* s : {opt ? &r.unfiltered_optimized->side : &r.unfiltered,
                                opt ? &r.filtered_optimized->side : &r.filtered}) {
      if (!s->ate) {
        continue;
      }
      for (const double e : s->ate->error_m) {
        if (std::isfinite(e)) {
          lo = std::min(lo, e);
          hi = std::max(hi, e);
        }
      }
    }
    legend.hi = hi > 0.0 ? hi : 1.0;
    legend.data_range = hi >= lo;
    legend.data_min = lo;
    legend.data_max = hi;
  } else {
    legend.title = "phase (cyclic)";
  }
  return legend;
}

// Widths in font heights (the px they had at 16 px), so they follow the UI scale and the font.
constexpr float kControlsEm = 24.375f;  // 390 px: the controls column left of the views
constexpr float kLabelRoomEm = 5.625f;  // 90 px: room right of an input for its label
constexpr float kViewsMinEm = 14.0f;    // the least the views get beside the controls

// The room a row of buttons needs right of an input on the same line: each label's width, its
// frame padding and the spacing before it, at the current font.
float buttons_room(std::initializer_list<const char*> labels) {
  const ImGuiStyle& style = ImGui::GetStyle();
  float w = 0.0f;
  for (const char* label : labels) {
    w += ImGui::CalcTextSize(label, nullptr, true).x + 2.0f * style.FramePadding.x +
         style.ItemSpacing.x;
  }
  return w;
}

// A view's header wrapped at `width` (a large UI scale), and the height it takes.
float header_h(const std::string& text, float width) {
  return ImGui::CalcTextSize(text.c_str(), nullptr, false, width).y +
         ImGui::GetStyle().ItemSpacing.y;
}
void header(const std::string& text, float width) {
  ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + width);
  ImGui::TextUnformatted(text.c_str());
  ImGui::PopTextWrapPos();
}

}  // namespace

std::vector<std::string> ReplayPanel::load(const TrustTable& workbench_table, double omega) {
  std::vector<std::string> warnings;
  try {
    warnings = model_.load(files, coloring, workbench_table, omega);
  } catch (...) {
    // The model keeps the last good load (view, table, export): the fields go back to the files
    // it was loaded from, so they never name files that are not what is shown (nor does the
    // session, which saves them).
    if (model_.loaded()) {
      files = model_.files();
    }
    throw;
  }
  files = model_.files();
  if (export_path.empty()) {
    export_path = model_.default_export_name();
  }
  return warnings;
}

void ReplayPanel::note_item(const char* name) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  items_[name] = {a.x, a.y, b.x, b.y};
}

void ReplayPanel::update(const TrustTable& workbench_table, long long revision, double omega) {
  model_.update(workbench_table, revision, omega, coloring);
}

void ReplayPanel::draw(const TrustTable& workbench_table, long long revision, double omega,
                       std::string& status) {
  update(workbench_table, revision, omega);
  // The views keep some room at a large scale in a small window (the inputs then narrow, their
  // labels keep their room, rows of buttons wrap).
  const float avail = ImGui::GetContentRegionAvail().x, font = ImGui::GetFontSize();
  // Wide enough for the statistics table's widest cells, whose text a narrower column would cut.
  const float controls_w = std::max(
      0.5f * avail,
      std::min(std::max(kControlsEm * font, statistics_width()), avail - kViewsMinEm * font));
  ImGui::BeginChild("##replay_controls", ImVec2(controls_w, 0), false);
  controls(workbench_table, omega, status);
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginChild("##replay_views", ImVec2(0, 0), false);
  if (model_.loaded()) {
    views(ImGui::GetContentRegionAvail());
  } else {
    ImGui::TextWrapped(
        "Open a TUM trajectory or a g2o pose graph with its phase source (a phase log, or the "
        "time of phase 0 of this gait) and, optionally, ground truth. Poses where the trust "
        "function is 0 are dropped; the filtered graph is drawn over the unfiltered one.");
  }
  ImGui::EndChild();
}

void ReplayPanel::controls(const TrustTable& workbench_table, double omega, std::string& status) {
  input_fields();
  load_button(workbench_table, omega, status);
  if (!model_.loaded()) {
    return;
  }
  const char* source = model_.is_simulation()    ? "(simulation: its two odometry runs)"
                       : !model_.gated_by_file() ? "(gated live by the Trust panel's rule)"
                                                 : "(gated by the table file)";
  same_line_if_fits(text_width(source));
  ImGui::TextDisabled("%s", source);
  ImGui::Separator();
  view_options();
  camera_buttons();
  timeline_slider();
  ImGui::Separator();
  statistics_table();
  ImGui::Separator();
  export_buttons(status);
}

// The files of the replay and where its phase and trust come from.
void ReplayPanel::input_fields() {
  ImGui::PushItemWidth(-kLabelRoomEm * ImGui::GetFontSize());
  ImGui::InputTextWithHint("input", "TUM, g2o or a simulation folder", &files.input);
  item_tooltip(
      "A TUM or KITTI trajectory, a g2o pose graph (2D or 3D) or a folder written by "
      "`gaittrust simulate`");
  ImGui::InputTextWithHint("stamps", "graph vertex or KITTI pose times", &files.stamps);
  item_tooltip(
      "A graph's vertex times: id,timestamp_s rows or a TUM file (without it the vertex "
      "id is the time)");
  if (ImGui::RadioButton("phase log", files.use_phase_log)) {
    files.use_phase_log = true;
  }
  item_tooltip("The gait phase of each pose from a timestamp_s,phase log");
  same_line_if_fits(checkbox_width("gait + t0"));
  if (ImGui::RadioButton("gait + t0", !files.use_phase_log)) {
    files.use_phase_log = false;
  }
  item_tooltip("The phase from this gait's temporal frequency and the time t0 of phase 0");
  if (files.use_phase_log) {
    ImGui::InputTextWithHint("log", "timestamp_s,phase CSV", &files.phase_log);
    item_tooltip("The phase log file: timestamp_s,phase rows");
  } else {
    ImGui::InputDouble("t0 (s)", &files.t0_s, 0.0, 0.0, "%.6f");
    item_tooltip("The time (s, the input's clock) at which the gait's phase is 0");
  }
  ImGui::InputTextWithHint("truth", "ground truth (optional)", &files.groundtruth);
  item_tooltip("A ground-truth TUM trajectory: both runs are aligned onto it and get ATE and RPE");
  if (ImGui::RadioButton("workbench rule", files.use_workbench_trust)) {
    files.use_workbench_trust = true;
  }
  item_tooltip("Gate by the Trust panel's table, again on every edit of the gait or the rule");
  same_line_if_fits(checkbox_width("trust file"));
  if (ImGui::RadioButton("trust file", !files.use_workbench_trust)) {
    files.use_workbench_trust = false;
  }
  item_tooltip("Gate by a trust table file (JSON, CSV or YAML)");
  if (!files.use_workbench_trust) {
    ImGui::InputTextWithHint("table", "trust table file", &files.trust_file);
    item_tooltip("The trust table file that gates the run");
  }
  ImGui::PopItemWidth();
}

void ReplayPanel::load_button(const TrustTable& workbench_table, double omega,
                              std::string& status) {
  if (ImGui::Button("Load")) {
    try {
      const auto warnings = load(workbench_table, omega);
      status = "replay: loaded " + files.input;
      for (const auto& w : warnings) {
        status += "; warning: " + w;
      }
    } catch (const std::exception& e) {
      status = e.what();
    }
  }
  item_tooltip("Read the files above; poses where G = 0 are dropped, a graph's gaps bridged");
}

// How the runs are drawn: layout, colouring, optimised or not, what else is shown.
void ReplayPanel::view_options() {
  int layout_i = static_cast<int>(layout);
  ImGui::RadioButton("overlaid", &layout_i, 0);
  item_tooltip("The filtered run drawn over the unfiltered one (faded)");
  same_line_if_fits(checkbox_width("side by side"));
  ImGui::RadioButton("side by side", &layout_i, 1);
  item_tooltip("Unfiltered left, filtered right, one camera for both");
  layout = static_cast<ReplayLayout>(layout_i);
  int color_i = static_cast<int>(coloring);
  ImGui::Text("colour by");
  same_line_if_fits(checkbox_width("phase"));
  ImGui::RadioButton("phase", &color_i, 0);
  item_tooltip("Each pose's marker by its gait phase (a cyclic map)");
  same_line_if_fits(checkbox_width("trust"));
  ImGui::RadioButton("trust", &color_i, 1);
  item_tooltip("Each pose's marker by its trust G: grey 0 to green 1");
  same_line_if_fits(checkbox_width("error"));
  ImGui::RadioButton("error", &color_i, 2);
  item_tooltip(
      "Each pose's marker by its ATE error (viridis, 0 to the largest of either run; "
      "needs ground truth)");
  coloring = static_cast<ReplayColoring>(color_i);
  if (model_.optimizable()) {
    // Before or after optimisation, both runs at once; the optimised view waits for the result.
    bool on = model_.show_optimized();
    if (ImGui::Checkbox("optimised", &on)) {
      model_.set_show_optimized(on);
    }
    item_tooltip(
        "Draw the vertices after the background optimisation (Ceres, g2o's chi2), "
        "off: as read and gated");
    const ReplayOptimizationProgress p = model_.optimization_progress();
    char state[128] = "";
    if (model_.optimized()) {
      std::snprintf(state, sizeof state, "(both sides optimised)");
    } else if (p.running) {
      std::snprintf(state, sizeof state, "(optimising %s: step %d, chi2 %.4g)", p.side.c_str(),
                    p.iteration, p.objective);
    } else if (!p.error.empty()) {
      std::snprintf(state, sizeof state, "(not optimised: see the notes)");
    }
    if (state[0] != '\0') {
      same_line_if_fits(text_width(state));
      ImGui::TextDisabled("%s", state);
    }
  }
  ImGui::Checkbox("pose axes", &axes);
  item_tooltip("Each pose as small axes: x red, y green, z blue");
  same_line_if_fits(checkbox_width("ground truth"));
  ImGui::Checkbox("ground truth", &show_groundtruth);
  item_tooltip("The ground truth in white, where the runs are aligned onto it");
  if (model_.is_simulation()) {
    same_line_if_fits(checkbox_width("maps"));
    ImGui::Checkbox("maps", &show_maps_);
    note_item("replay maps");
    item_tooltip("The simulation's map points (overlaid: the filtered map only)");
  }
}

void ReplayPanel::camera_buttons() {
  if (ImGui::Button("3D")) {
    camera = render::OrbitCamera{};
  }
  item_tooltip("The default oblique view (left drag orbits, right drag pans, the wheel zooms)");
  same_line_if_fits(button_width("Top"));
  if (ImGui::Button("Top")) {
    camera.top();
  }
  item_tooltip("Look along -z");
  same_line_if_fits(button_width("Front"));
  if (ImGui::Button("Front")) {
    camera.front();
  }
  item_tooltip("Look along -x");
  same_line_if_fits(button_width("Fit"));
  if (ImGui::Button("Fit")) {
    camera.zoom = 1.0;
    camera.pan_x = camera.pan_y = 0.0;
  }
  note_item("replay Fit");
  item_tooltip(
      "Zoom and pan back so what is shown (the runs, and the ground truth and maps when on) "
      "fills the view, the direction kept");
}

// Timeline: everything up to the chosen time is drawn; the last pose is marked.
void ReplayPanel::timeline_slider() {
  const Replay& r = model_.replay();
  const auto [t_first, t_last] = model_.time_span_s();
  const double t_now = t_first + timeline * (t_last - t_first);
  char label[64];
  std::snprintf(label, sizeof label, "t = %.3f s", t_now);
  ImGui::SetNextItemWidth(-1);
  const double zero = 0.0, one = 1.0;
  ImGui::SliderScalar("##timeline", ImGuiDataType_Double, &timeline, &zero, &one, label);
  item_tooltip("Draw the runs up to this time; the last pose is marked (large axes in a circle)");
  const std::size_t shown = visible_until(r.unfiltered.poses, t_now);
  if (shown > 0) {
    const std::size_t i = shown - 1;
    const double e =
        r.unfiltered.ate ? r.unfiltered.ate->error_m[i] : std::numeric_limits<double>::quiet_NaN();
    ImGui::Text("pose %zu: phase %.3f, G %.2f, error %s", i, r.phase[i], r.trust[i],
                std::isfinite(e) ? (std::to_string(e).substr(0, 6) + " m").c_str() : "-");
  }
}

// Export of the filtered run, and of the optimised graphs once they are there.
void ReplayPanel::export_buttons(std::string& status) {
  ImGui::SetNextItemWidth(-buttons_room({"Export"}));
  ImGui::InputText("##export", &export_path);
  item_tooltip("The file Export writes the filtered run to");
  ImGui::SameLine();
  if (ImGui::Button("Export")) {
    try {
      export_filtered(export_path);
      status = "replay: wrote " + export_path;
    } catch (const std::exception& e) {
      status = e.what();
    }
  }
  item_tooltip("Write the filtered run: a trajectory as TUM, a graph as g2o (atomically)");
  if (model_.optimizable()) {
    ImGui::SetNextItemWidth(-buttons_room({"Opt. filtered", "Opt. unfiltered"}));
    ImGui::InputText("##export_optimized", &optimized_export_path);
    item_tooltip("The file the optimised graph buttons write (g2o)");
    for (const bool filtered : {true, false}) {
      ImGui::SameLine();
      ImGui::BeginDisabled(!model_.optimized());
      if (ImGui::Button(filtered ? "Opt. filtered" : "Opt. unfiltered")) {
        try {
          export_optimized(optimized_export_path, filtered);
          status = "replay: wrote the optimised " +
                   std::string(filtered ? "filtered" : "unfiltered") + " graph to " +
                   optimized_export_path;
        } catch (const std::exception& e) {
          status = e.what();
        }
      }
      ImGui::EndDisabled();
      item_tooltip(!model_.optimized() ? "Waits for the background optimisation to finish"
                   : filtered          ? "Write the optimised filtered graph (g2o, atomically)"
                                       : "Write the optimised unfiltered graph (g2o, atomically)");
    }
  }
}

float ReplayPanel::statistics_width() const {
  if (!model_.loaded()) {
    return 0.0f;
  }
  const ReplayStatistics st = model_.statistics();
  float name = ImGui::CalcTextSize("").x, unfiltered = ImGui::CalcTextSize("unfiltered").x,
        filtered = ImGui::CalcTextSize("filtered").x;
  for (const auto& row : st.rows) {
    name = std::max(name, ImGui::CalcTextSize(row.name.c_str()).x);
    unfiltered = std::max(unfiltered, ImGui::CalcTextSize(row.unfiltered.c_str()).x);
    filtered = std::max(filtered, ImGui::CalcTextSize(row.filtered.c_str()).x);
  }
  // Each cell's padding, the borders, and the controls column's scrollbar.
  const ImGuiStyle& style = ImGui::GetStyle();
  return name + unfiltered + filtered + 3.0f * (2.0f * style.CellPadding.x + 1.0f) +
         style.ScrollbarSize + 1.0f;
}

void ReplayPanel::statistics_table() const {
  const ReplayStatistics st = model_.statistics();
  if (ImGui::BeginTable(
          "##replay_stats", 3,
          ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
    ImGui::TableSetupColumn("");
    ImGui::TableSetupColumn("unfiltered");
    ImGui::TableSetupColumn("filtered");
    ImGui::TableHeadersRow();
    for (const auto& row : st.rows) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(row.name.c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(row.unfiltered.c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(row.filtered.c_str());
    }
    ImGui::EndTable();
  }
  for (const auto& note : st.notes) {
    ImGui::TextUnformatted(note.c_str());
  }
}

void ReplayPanel::views(ImVec2 size) {
  const Replay& r = model_.replay();
  const auto [t_first, t_last] = model_.time_span_s();
  const double t_now = t_first + timeline * (t_last - t_first);
  const auto& truth = model_.groundtruth();
  const Trajectory& shown_unfiltered = model_.shown_unfiltered();
  const Trajectory& shown_filtered = model_.shown_filtered();
  render::PoseGraphLayer gt, unfiltered, filtered;
  if (truth && show_groundtruth) {
    gt.poses = &*truth;
    gt.edges = &model_.groundtruth_edges();
    gt.edge_color = IM_COL32(235, 235, 235, 255);
    gt.alpha = 0.5f;
    gt.axes = false;
    gt.visible = visible_until(*truth, t_now);
  }
  unfiltered.poses = &shown_unfiltered;
  unfiltered.edges = &r.unfiltered.edges;
  unfiltered.loop = &r.unfiltered.loop;
  unfiltered.marker_colors = &model_.colors_unfiltered();
  unfiltered.axes = axes;
  unfiltered.edge_color = IM_COL32(150, 160, 190, 255);
  unfiltered.visible = visible_until(shown_unfiltered, t_now);
  filtered.poses = &shown_filtered;
  filtered.edges = &r.filtered.edges;
  filtered.loop = &r.filtered.loop;
  filtered.marker_colors = &model_.colors_filtered();
  filtered.axes = axes;
  filtered.edge_color = IM_COL32(90, 210, 240, 255);
  filtered.visible = visible_until(shown_filtered, t_now);
  if (model_.is_simulation() && show_maps_) {
    // The maps are in the world frame the runs started in (each run's first pose is true), so
    // they are drawn as they are, not moved by the runs' ATE alignments.
    if (layout == ReplayLayout::side_by_side) {  // overlaid, only the filtered map
      unfiltered.map_points = &model_.map_unfiltered().points;
      unfiltered.map_colors = &model_.map_unfiltered().colors;
    }
    filtered.map_points = &model_.map_filtered().points;
    filtered.map_colors = &model_.map_filtered().colors;
  }
  if (filtered.visible > 0) {
    filtered.highlight = filtered.visible - 1;
  }
  const render::PoseGraphViewStyle style;
  const render::ColourLegend legend = marker_legend(model_, coloring);
  // Framed at zoom 1 (Fit): what is shown, the hidden ground truth and maps left out.
  last_framed = model_.bounds({.groundtruth = gt.poses != nullptr,
                               .map_unfiltered = unfiltered.map_points != nullptr,
                               .map_filtered = filtered.map_points != nullptr});
  // The headers wrap where the views are narrow (a large UI scale): the views get what is left.
  const std::string optimised = model_.showing_optimized() ? ", optimised" : "";
  if (layout == ReplayLayout::overlay) {
    unfiltered.alpha = 0.3f;
    const std::string text =
        "unfiltered (faded) and filtered (bright)" + optimised +
        (model_.is_simulation() ? ", world frame, ground truth white, filtered map"
         : truth                ? ", aligned onto the ground truth (white)"
                                : "");
    const float label_h = header_h(text, size.x);
    header(text, size.x);
    std::vector<render::PoseGraphLayer> layers;
    if (gt.poses) {
      layers.push_back(gt);
    }
    layers.push_back(unfiltered);
    layers.push_back(filtered);
    last_draw = render::draw_pose_graph_view("##replay_view", ImVec2(size.x, size.y - label_h),
                                             layers, last_framed, model_.axis_length_m(), camera,
                                             style, true, &legend);
    note_item("replay view");
  } else {
    const float w = 0.5f * (size.x - ImGui::GetStyle().ItemSpacing.x);
    if (unfiltered.visible > 0) {
      unfiltered.highlight = unfiltered.visible - 1;
    }
    const std::string left_text =
        "unfiltered: " + std::to_string(shown_unfiltered.poses.size()) + " poses" + optimised;
    const std::string right_text =
        "filtered: " + std::to_string(shown_filtered.poses.size()) + " poses" + optimised;
    // One height for both headers, so the two views line up.
    const float label_h = std::max(header_h(left_text, w), header_h(right_text, w));
    const float top_y = ImGui::GetCursorPosY();
    ImGui::BeginGroup();
    header(left_text, w);
    ImGui::SetCursorPosY(top_y + label_h);
    std::vector<render::PoseGraphLayer> left;
    if (gt.poses) {
      left.push_back(gt);
    }
    left.push_back(unfiltered);
    const auto a = render::draw_pose_graph_view("##replay_left", ImVec2(w, size.y - label_h), left,
                                                last_framed, model_.axis_length_m(), camera, style,
                                                true, &legend);
    note_item("replay view");
    ImGui::EndGroup();
    ImGui::SameLine();
    ImGui::BeginGroup();
    header(right_text, w);
    ImGui::SetCursorPosY(top_y + label_h);
    std::vector<render::PoseGraphLayer> right;
    if (gt.poses) {
      right.push_back(gt);
    }
    right.push_back(filtered);
    const auto b = render::draw_pose_graph_view("##replay_right", ImVec2(w, size.y - label_h),
                                                right, last_framed, model_.axis_length_m(), camera,
                                                style, true, &legend);
    ImGui::EndGroup();
    last_draw = {a.axes_drawn + b.axes_drawn, a.edges_drawn + b.edges_drawn,
                 a.markers_drawn + b.markers_drawn, a.map_points_drawn + b.map_points_drawn};
  }
}

}  // namespace gaittrust::gui
