#include "gui/workbench.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <gaittrust/error.hpp>
#include <gaittrust/io/atomic_file.hpp>
#include <gaittrust/presets.hpp>
#include <gaittrust/render/deviation_plot.hpp>
#include <gaittrust/timing.hpp>

namespace gaittrust::gui {

namespace {

constexpr float kLeftWidth = 370.0f;
constexpr float kRightWidth = 360.0f;
constexpr float kStatusHeight = 28.0f;

// Worst (largest) deviation among the samples inside an interval.
double worst_inside(const DeviationCurve& c, const TrustInterval& iv) {
  double worst = 0.0;
  for (int i = 0; i < c.samples; ++i) {
    if (iv.contains(c.phase(i))) {
      worst = std::max(worst, c.deviation_deg[i]);
    }
  }
  return worst;
}

}  // namespace

Workbench::Workbench() : path_field_("sidewind.gait.json") {
  recompute();
}

void Workbench::recompute() {
  if (computed_revision_ != doc.revision()) {
    const auto t0 = std::chrono::steady_clock::now();
    compute_curve(doc.gait(), doc.rule().samples, workspace_, curve);
    table = make_trust_table(curve, doc.rule(), doc.gait().name);
    minima = local_minima(curve);
    curve_compute_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    int best = 0, worst = 0;
    for (int i = 0; i < curve.samples; ++i) {
      if (curve.deviation_deg[i] < curve.deviation_deg[best]) {
        best = i;
      }
      if (curve.deviation_deg[i] > curve.deviation_deg[worst]) {
        worst = i;
      }
    }
    aligned_pose = evaluate_pose(doc.gait(), curve.phase(best));
    deviated_pose = evaluate_pose(doc.gait(), curve.phase(worst));
    computed_revision_ = doc.revision();
    posed_phase_ = -1.0;
  }
  update_poses();
}

void Workbench::update_poses() {
  if (posed_phase_ == view.phase) {
    return;
  }
  pose = evaluate_pose(doc.gait(), view.phase);
  posed_phase_ = view.phase;
}

void Workbench::export_trust(const std::string& path, io::TrustFileFormat format) {
  recompute();
  io::write_trust_file(path, table, format);
  last_export = path;
}

void Workbench::request_quit() {
  if (doc.dirty()) {
    pending_ = Pending::quit;
    open_modal_ = true;
  } else {
    quit_confirmed_ = true;
  }
}

void Workbench::request_open(const std::string& path) {
  if (doc.dirty()) {
    pending_ = Pending::open;
    pending_path_ = path;
    open_modal_ = true;
    return;
  }
  open_reporting(path);
}

void Workbench::open_reporting(const std::string& path) {
  try {
    open_now(path);
    status = "opened " + path;
  } catch (const std::exception& e) {
    status = e.what();
  }
}

void Workbench::open_now(const std::string& path) {
  doc.open(path);
  path_field_ = path;
}

void Workbench::frame(double now_s, double dt_s) {
  advance_playback(dt_s);
  shortcuts();
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoCollapse;
  const float body_h = display.y - kStatusHeight;
  const float centre_w = std::max(200.0f, display.x - kLeftWidth - kRightWidth);

  ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(kLeftWidth, body_h), ImGuiCond_FirstUseEver);
  const std::string title =
      std::string("Gait") + (doc.dirty() ? " (unsaved changes)" : "") + "###gait";
  if (ImGui::Begin(title.c_str(), nullptr, fixed)) {
    file_panel();
    ImGui::Separator();
    gait_editor_panel(now_s);
  }
  ImGui::End();
  recompute();  // the edits of this frame show in this frame's plot and 3D view

  ImGui::SetNextWindowPos(ImVec2(kLeftWidth, 0), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(centre_w, body_h * 0.52f), ImGuiCond_FirstUseEver);
  if (ImGui::Begin("3D view", nullptr, fixed)) {
    view_panel();
  }
  ImGui::End();

  ImGui::SetNextWindowPos(ImVec2(kLeftWidth, body_h * 0.52f), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(centre_w, body_h * 0.48f), ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Deviation", nullptr, fixed)) {
    plot_panel(now_s);
  }
  ImGui::End();
  recompute();

  ImGui::SetNextWindowPos(ImVec2(kLeftWidth + centre_w, 0), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(kRightWidth, body_h), ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Trust", nullptr, fixed)) {
    trust_panel(now_s);
    ImGui::Separator();
    timing_panel();
  }
  ImGui::End();
  recompute();

  // The replay panel covers the 3D view and the plot; the gait and its trust rule stay in reach.
  if (replay.open) {
    ImGui::SetNextWindowPos(ImVec2(kLeftWidth, 0), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(display.x - kLeftWidth, body_h), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowBgAlpha(1.0f);  // opaque: the panels under it must not show through
    if (ImGui::Begin("Replay", &replay.open, fixed)) {
      replay.draw(table, doc.revision(), doc.gait().temporal_freq_rad_s, status);
    }
    ImGui::End();
  }

  status_bar();
  unsaved_changes_modal();
}

void Workbench::shortcuts() {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) {
    return;  // typing in a field: its own undo
  }
  if (io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Z), false)) {
    if (io.KeyShift) {
      if (doc.redo()) {
        status = "redo";
      }
    } else if (doc.undo()) {
      status = "undo";
    }
  }
  if (io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Y), false) && doc.redo()) {
    status = "redo";
  }
}

void Workbench::advance_playback(double dt_s) {
  if (!view.playing) {
    return;
  }
  double rate = view.play_speed * std::fabs(doc.gait().cycles_per_s());
  if (view.dwell_playback && table.evaluate(view.phase) > 0.0) {
    rate /= std::max(1.0, timing.dwell_factor);
  }
  view.phase = wrap_phase(view.phase + rate * dt_s);
}

void Workbench::file_panel() {
  ImGui::SetNextItemWidth(-1);
  ImGui::InputTextWithHint("##path", "gait file path", &path_field_);
  if (ImGui::Button("Open")) {
    request_open(path_field_);
  }
  ImGui::SameLine();
  auto save_to = [&](const std::string& path) {
    try {
      doc.save_as(path);
      status = "saved " + doc.path();
    } catch (const std::exception& e) {
      status = e.what();
    }
  };
  if (ImGui::Button("Save")) {
    save_to(doc.path().empty() ? path_field_ : doc.path());
  }
  ImGui::SameLine();
  if (ImGui::Button("Save as")) {
    save_to(path_field_);
  }
  ImGui::SameLine();
  if (ImGui::BeginCombo("##recent", "Recent",
                        ImGuiComboFlags_NoPreview | ImGuiComboFlags_PopupAlignLeft)) {
    for (const auto& r : doc.recent_files()) {
      if (ImGui::Selectable(r.c_str())) {
        path_field_ = r;
        request_open(r);
      }
    }
    if (doc.recent_files().empty()) {
      ImGui::TextDisabled("no recent files");
    }
    ImGui::EndCombo();
  }
  ImGui::TextDisabled("%s%s", doc.path().empty() ? "(not saved yet)" : doc.path().c_str(),
                      doc.dirty() ? "  *" : "");
  if (ImGui::Checkbox("SLAM replay panel", &replay.open) && replay.open) {
    ImGui::SetWindowFocus("Replay");
  }
}

namespace {

// Applies an edited value; a rejected one leaves the document as it was and a message.
bool apply_value(Document& doc, std::string& status, const std::string& key, double v,
                 double now_s) {
  try {
    doc.set_value(key, v, now_s);
  } catch (const InputError& e) {
    status = e.what();
    return false;
  }
  return true;
}

// A slider bound to a document key: Ctrl+click types a value. Rejected values leave a message.
bool key_slider(Document& doc, std::string& status, const char* label, const std::string& key,
                double lo, double hi, const char* fmt, double now_s) {
  double v = doc.value(key);
  ImGui::SetNextItemWidth(-150);
  const bool changed = ImGui::SliderScalar(label, ImGuiDataType_Double, &v, &lo, &hi, fmt);
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("%s (Ctrl+click to type a value)", key.c_str());
  }
  return changed && apply_value(doc, status, key, v, now_s);
}

bool key_int_slider(Document& doc, std::string& status, const char* label, const std::string& key,
                    int lo, int hi, double now_s) {
  int v = static_cast<int>(doc.value(key));
  ImGui::SetNextItemWidth(-150);
  return ImGui::SliderInt(label, &v, lo, hi) && apply_value(doc, status, key, v, now_s);
}

}  // namespace

void Workbench::gait_editor_panel(double now_s) {
  const Gait& g = doc.gait();
  if (ImGui::BeginCombo("preset", g.name.c_str())) {
    for (const Gait& p : presets()) {
      if (ImGui::Selectable(p.name.c_str(), p.name == g.name)) {
        doc.set_gait(p);
      }
      if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("%s", p.description.c_str());
      }
    }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  const auto preset = find_preset(g.name);
  ImGui::BeginDisabled(!preset || *preset == g);
  if (ImGui::Button("Reset") && preset) {
    doc.set_gait(*preset);
  }
  ImGui::EndDisabled();
  ImGui::BeginDisabled(!doc.can_undo());
  if (ImGui::Button("Undo")) {
    doc.undo();
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!doc.can_redo());
  if (ImGui::Button("Redo")) {
    doc.redo();
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::TextDisabled("Ctrl+Z, Ctrl+Shift+Z");

  if (ImGui::CollapsingHeader("Robot", ImGuiTreeNodeFlags_DefaultOpen)) {
    key_int_slider(doc, status, "joints", "robot.joints", kMinJoints, 64, now_s);
    key_slider(doc, status, "module length (m)", "robot.module_length_m", 0.01, 0.5, "%.4f", now_s);
    int first = g.robot.first_joint == WaveKind::lateral ? 0 : 1;
    if (ImGui::Combo("first joint", &first, "lateral\0dorsal\0")) {
      Gait next = g;
      next.robot.first_joint = first == 0 ? WaveKind::lateral : WaveKind::dorsal;
      doc.set_gait(next);
    }
    key_slider(doc, status, "camera pitch (deg)", "robot.camera_mount.pitch_deg", -90, 90, "%.1f",
               now_s);
    key_slider(doc, status, "camera yaw (deg)", "robot.camera_mount.yaw_deg", -90, 90, "%.1f",
               now_s);
  }
  for (const char* wave : {"lateral", "dorsal"}) {
    if (!ImGui::CollapsingHeader(wave, ImGuiTreeNodeFlags_DefaultOpen)) {
      continue;
    }
    ImGui::PushID(wave);
    const std::string w = wave;
    key_slider(doc, status, "amplitude (rad)", w + ".amplitude_rad", 0.0, 1.6, "%.4f", now_s);
    key_slider(doc, status, "slope (rad/joint)", w + ".amplitude_slope_rad", -0.2, 0.2, "%.4f",
               now_s);
    key_slider(doc, status, "offset (rad)", w + ".offset_rad", -1.0, 1.0, "%.4f", now_s);
    key_slider(doc, status, "spatial (rad/module)", w + ".spatial_freq_rad", 0.0, 3.1416, "%.5f",
               now_s);
    key_slider(doc, status, "spatial (cycles/module)", w + ".spatial_freq_cycles", 0.0, 0.5, "%.5f",
               now_s);
    key_int_slider(doc, status, "temporal multiplier", w + ".temporal_multiplier", 1, 8, now_s);
    ImGui::PopID();
  }
  if (ImGui::CollapsingHeader("Timing", ImGuiTreeNodeFlags_DefaultOpen)) {
    key_slider(doc, status, "phase shift (rad)", "dorsal_phase_shift_rad", -3.1416, 3.1416, "%.4f",
               now_s);
    key_slider(doc, status, "temporal freq (rad/s)", "temporal_freq_rad_s", 0.0, 20.0, "%.4f",
               now_s);
  }
}

void Workbench::view_panel() {
  if (ImGui::Button("Top")) {
    view.camera.top();
  }
  ImGui::SameLine();
  if (ImGui::Button("Side")) {
    view.camera.side();
  }
  ImGui::SameLine();
  if (ImGui::Button("Front")) {
    view.camera.front();
  }
  ImGui::SameLine();
  ImGui::Checkbox("ghosts (most aligned, most deviated)", &view.ghosts);
  ImGui::SameLine();
  ImGui::TextDisabled("phase %.3f  deviation %.2f deg", view.phase, pose.deviation_deg);
  std::vector<const GaitPose*> ghosts;
  if (view.ghosts) {
    ghosts = {&aligned_pose, &deviated_pose};
  }
  render::draw_snake_view("##snake", ImGui::GetContentRegionAvail(), pose, ghosts,
                          doc.gait().robot.module_length_m, view.camera, render::SnakeViewStyle{},
                          true);
}

void Workbench::plot_panel(double now_s) {
  if (ImGui::Button(view.playing ? "Pause" : "Play")) {
    view.playing = !view.playing;
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(140);
  const double slow = 0.05, fast = 2.0;
  ImGui::SliderScalar("##speed", ImGuiDataType_Double, &view.play_speed, &slow, &fast,
                      "speed %.2fx");
  ImGui::SameLine();
  ImGui::Checkbox("slow down where trusted", &view.dwell_playback);
  ImGui::SameLine();
  ImGui::Checkbox("angular speed", &view.show_speed);
  render::DeviationPlotInput in;
  in.curve = &curve;
  in.trust = &table;
  in.overlay = overlay ? &*overlay : nullptr;
  in.minima = &minima;
  in.show_speed = view.show_speed;
  in.show_threshold = doc.rule().kind == TrustRuleKind::threshold;
  render::DeviationPlotState state{view.phase, doc.rule().threshold_deg};
  const auto change =
      render::draw_deviation_plot("##deviation", ImGui::GetContentRegionAvail(), in, state, true);
  if (change.cursor) {
    view.phase = state.cursor_phase;
  }
  if (change.threshold) {
    apply_value(doc, status, "rule.threshold_deg", std::round(state.threshold_deg * 100.0) / 100.0,
                now_s);
  }
}

void Workbench::trust_panel(double now_s) {
  const TrustRule& rule = doc.rule();
  int kind = static_cast<int>(rule.kind);
  ImGui::TextUnformatted("Rule");
  bool kind_changed = ImGui::RadioButton("threshold", &kind, 0);
  ImGui::SameLine();
  kind_changed |= ImGui::RadioButton("window", &kind, 1);
  ImGui::SameLine();
  kind_changed |= ImGui::RadioButton("smooth", &kind, 2);
  if (kind_changed) {
    apply_value(doc, status, "rule.kind", kind, now_s);
  }
  switch (rule.kind) {
    case TrustRuleKind::threshold:
      key_slider(doc, status, "threshold (deg)", "rule.threshold_deg", 0.0, 180.0, "%.2f", now_s);
      break;
    case TrustRuleKind::window:
      key_slider(doc, status, "window (phase)", "rule.window", 0.001, 0.25, "%.4f", now_s);
      break;
    case TrustRuleKind::smooth:
      key_slider(doc, status, "G = 1 below (deg)", "rule.full_deg", 0.0, 180.0, "%.2f", now_s);
      key_slider(doc, status, "G = 0 above (deg)", "rule.zero_deg", 0.0, 180.0, "%.2f", now_s);
      break;
  }
  bool limit = rule.max_speed_deg_s.has_value();
  if (ImGui::Checkbox("speed limit", &limit)) {
    doc.set_value("rule.max_speed_deg_s", limit ? 360.0 : -1.0, now_s);
  }
  if (limit) {
    key_slider(doc, status, "max speed (deg/s)", "rule.max_speed_deg_s", 0.0, 2000.0, "%.0f",
               now_s);
  }
  key_int_slider(doc, status, "samples", "rule.samples", 100, 10000, now_s);

  ImGui::Text("trusted: %.1f %% of the cycle", 100.0 * table.trusted_fraction());
  if (table.kind == TrustKind::step) {
    if (ImGui::BeginTable("intervals", 4,
                          ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY,
                          ImVec2(0, 150))) {
      ImGui::TableSetupColumn("begin");
      ImGui::TableSetupColumn("end");
      ImGui::TableSetupColumn("width");
      ImGui::TableSetupColumn("worst (deg)");
      ImGui::TableHeadersRow();
      for (const auto& iv : table.intervals) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::Text("%.4f", iv.begin);
        ImGui::TableNextColumn();
        ImGui::Text("%.4f", iv.end);
        ImGui::TableNextColumn();
        ImGui::Text("%.4f", iv.width());
        ImGui::TableNextColumn();
        ImGui::Text("%.2f", worst_inside(curve, iv));
      }
      ImGui::EndTable();
    }
  } else {
    ImGui::TextDisabled("sampled table: %zu samples", table.samples.size());
  }

  ImGui::Separator();
  ImGui::TextUnformatted("Export");
  int f = static_cast<int>(export_format);
  if (ImGui::Combo("format", &f, "JSON\0CSV\0YAML\0C++ header\0")) {
    export_format = static_cast<io::TrustFileFormat>(f);
    static const char* ext[] = {".json", ".csv", ".yaml", ".hpp"};
    const auto dot = export_path.find_last_of('.');
    export_path = (dot == std::string::npos ? export_path : export_path.substr(0, dot)) + ext[f];
  }
  ImGui::SetNextItemWidth(-70);
  ImGui::InputText("##export", &export_path);
  ImGui::SameLine();
  if (ImGui::Button("Export")) {
    try {
      export_trust(export_path, export_format);
      status = "exported " + export_path;
    } catch (const std::exception& e) {
      status = e.what();
    }
  }
  if (!last_export.empty()) {
    ImGui::TextWrapped("written: %s", last_export.c_str());
  }

  ImGui::TextUnformatted("Overlay a trust table");
  ImGui::SetNextItemWidth(-70);
  ImGui::InputTextWithHint("##overlay", "*.trust.json / .csv / .yaml", &overlay_field_);
  ImGui::SameLine();
  if (ImGui::Button("Load")) {
    try {
      overlay = io::read_trust_file(overlay_field_);
      overlay_path = overlay_field_;
      status = "overlay " + overlay_path;
    } catch (const std::exception& e) {
      status = e.what();
    }
  }
  if (overlay) {
    ImGui::TextDisabled("overlay (purple): %s", overlay_path.c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("clear")) {
      overlay.reset();
    }
  }
}

void Workbench::timing_panel() {
  ImGui::TextUnformatted("Gait timing (slow down where trusted)");
  const double one = 1.0, ten = 10.0, lo_rate = 1.0, hi_rate = 120.0;
  ImGui::SetNextItemWidth(-150);
  ImGui::SliderScalar("dwell factor", ImGuiDataType_Double, &timing.dwell_factor, &one, &ten,
                      "%.2fx");
  ImGui::SetNextItemWidth(-150);
  ImGui::SliderScalar("camera rate (Hz)", ImGuiDataType_Double, &timing.camera_rate_hz, &lo_rate,
                      &hi_rate, "%.0f");
  const DwellTiming t = dwell_timing(table, doc.gait().temporal_freq_rad_s, timing.dwell_factor,
                                     timing.camera_rate_hz);
  const DwellTiming plain =
      dwell_timing(table, doc.gait().temporal_freq_rad_s, 1.0, timing.camera_rate_hz);
  ImGui::Text("cycle time: %.3f s (without dwell %.3f s)", t.cycle_time_s, t.nominal_cycle_time_s);
  ImGui::Text("time trusted: %.1f %% (without dwell %.1f %%)", 100.0 * t.trusted_time_share,
              100.0 * plain.trusted_time_share);
  ImGui::Text("trusted frames/s: %.2f (without dwell %.2f)", t.trusted_frames_per_s,
              plain.trusted_frames_per_s);
}

void Workbench::status_bar() {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(0, display.y - kStatusHeight));
  ImGui::SetNextWindowSize(ImVec2(display.x, kStatusHeight));
  ImGui::Begin("##status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus);
  ImGui::Text("curve: %d joints x %d samples in %.3f ms  |  frame %.1f ms  |  %s%s",
              doc.gait().robot.joints, curve.samples, curve_compute_ms, last_frame_ms,
              doc.dirty() ? "unsaved changes  |  " : "", status.c_str());
  ImGui::End();
}

void Workbench::unsaved_changes_modal() {
  if (open_modal_) {
    ImGui::OpenPopup("Unsaved changes");
    open_modal_ = false;
  }
  if (!ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    return;
  }
  ImGui::Text("The gait has unsaved changes%s.",
              doc.path().empty() ? "" : (" to " + doc.path()).c_str());
  ImGui::TextUnformatted(pending_ == Pending::quit ? "Save them before quitting?"
                                                   : "Save them before opening another file?");
  auto proceed = [&] {
    if (pending_ == Pending::quit) {
      quit_confirmed_ = true;
    } else if (pending_ == Pending::open) {
      open_reporting(pending_path_);
    }
    pending_ = Pending::none;
    ImGui::CloseCurrentPopup();
  };
  if (ImGui::Button("Save")) {
    try {
      doc.save_as(doc.path().empty() ? path_field_ : doc.path());
      proceed();
    } catch (const std::exception& e) {
      status = e.what();
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard changes")) {
    proceed();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) {
    pending_ = Pending::none;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

}  // namespace gaittrust::gui
