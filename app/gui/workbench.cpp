#include "gui/workbench.hpp"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/io/atomic_file.hpp>
#include <gaittrust/presets.hpp>
#include <gaittrust/timing.hpp>

#include "gui/panels.hpp"

namespace gaittrust::gui {

namespace {

constexpr float kLeftWidth = 370.0f;
constexpr float kRightWidth = 360.0f;

// Document::set_value names "--set" as the source of a rejected value; an edit made by another
// option (--drag) must name that option instead.
InputError blamed_on(const InputError& e, const std::string& origin) {
  const std::string& source = e.source();
  if (source.rfind("--set", 0) != 0) {
    return e;
  }
  return e.with_source(origin + source.substr(5));
}

}  // namespace

Workbench::Workbench() {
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
  timing.update(computed_revision_, doc.gait().name, curve, table, doc.timing());
  update_poses();
}

void Workbench::update_poses() {
  if (posed_phase_ == view.phase) {
    return;
  }
  pose = evaluate_pose(doc.gait(), view.phase);
  posed_phase_ = view.phase;
}

void Workbench::open_now(const std::string& path) {
  doc.open(path);
  fields.gait_path = path;
}

// ---- the one action path ----

void Workbench::apply_actions(OnError on_error) {
  for (const Action& a : actions.take()) {
    try {
      apply(a);
    } catch (const std::exception& e) {
      if (on_error == OnError::rethrow) {
        throw;
      }
      status = e.what();
    }
  }
}

void Workbench::apply(const Action& a) {
  std::visit([this](const auto& x) { apply_one(x); }, a);
}

void Workbench::apply_one(const action::SetValue& a) {
  try {
    doc.set_value(a.key, a.value, a.now_s);
  } catch (const InputError& e) {
    if (a.origin.empty()) {
      throw;
    }
    throw blamed_on(e, a.origin);
  }
}

void Workbench::apply_one(const action::SetGait& a) {
  doc.set_gait(a.gait);
}

void Workbench::apply_one(const action::SetRule& a) {
  doc.set_rule(a.rule);
}

void Workbench::apply_one(const action::ResetToPreset&) {
  if (const auto preset = find_preset(doc.gait().name)) {
    doc.set_gait(*preset);
  }
}

void Workbench::apply_one(const action::Undo&) {
  if (doc.undo()) {
    status = "undo";
  }
}

void Workbench::apply_one(const action::Redo&) {
  if (doc.redo()) {
    status = "redo";
  }
}

void Workbench::apply_one(const action::Open& a) {
  if (doc.dirty()) {
    pending_ = Pending::open;
    pending_path_ = a.path;
    return;
  }
  open_now(a.path);
  status = "opened " + a.path;
}

void Workbench::apply_one(const action::Save& a) {
  apply_one(action::SaveAs{doc.path().empty() ? a.fallback_path : doc.path()});
}

void Workbench::apply_one(const action::SaveAs& a) {
  doc.save_as(a.path);
  status = "saved " + doc.path();
}

void Workbench::apply_one(const action::ExportTrust& a) {
  recompute();
  io::write_trust_file(a.path, table, a.format);
  last_export = a.path;
  status = "exported " + a.path;
}

void Workbench::apply_one(const action::ExportTiming& a) {
  recompute();
  if (!timing.table()) {
    throw InputError("export", a.path, "expected a timing to export (" + timing.message() + ")");
  }
  io::write_timing_file(a.path, *timing.table(), a.format);
  last_export = a.path;
  status = "exported " + a.path;
}

void Workbench::apply_one(const action::LoadOverlay& a) {
  overlay = io::read_trust_file(a.path);
  overlay_path = a.path;
  status = "overlay " + a.path;
}

void Workbench::apply_one(const action::ClearOverlay&) {
  overlay.reset();
}

void Workbench::apply_one(const action::Quit&) {
  if (doc.dirty()) {
    pending_ = Pending::quit;
  } else {
    quit_confirmed_ = true;
  }
}

void Workbench::apply_one(const action::AnswerUnsaved& a) {
  using Choice = action::AnswerUnsaved::Choice;
  if (pending_ == Pending::none) {
    return;
  }
  if (a.choice == Choice::cancel) {
    pending_ = Pending::none;
    return;
  }
  if (a.choice == Choice::save) {
    // A failed save keeps the question open: the dialog shows again with the message.
    apply_one(action::Save{fields.gait_path});
  }
  const Pending what = std::exchange(pending_, Pending::none);
  if (what == Pending::quit) {
    quit_confirmed_ = true;
  } else {
    open_now(pending_path_);
    status = "opened " + pending_path_;
  }
}

// ---- the frame ----

void Workbench::advance_playback(double dt_s) {
  if (!view.playing) {
    return;
  }
  const double cycles = view.play_speed * std::fabs(doc.gait().cycles_per_s()) * dt_s;
  // Following the Gait timing panel's table, one cycle lasts its cycle time (times the speed).
  if (!view.dwell_playback || !timing.table()) {
    view.phase = wrap_phase(view.phase + cycles);
    return;
  }
  view.phase = advance_on_timing(*timing.table(), view.phase, view.play_speed * dt_s);
}

void Workbench::frame(double now_s, double dt_s) {
  // The one point of the frame where the document changes: every panel below draws this state.
  apply_actions();
  recompute();
  advance_playback(dt_s);
  update_poses();

  PanelContext c{*this, view, fields, replay.open, drawn, actions, now_s};
  keyboard_shortcuts(c);
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoCollapse;
  const float body_h = display.y - kStatusBarHeight;
  const float centre_w = std::max(200.0f, display.x - kLeftWidth - kRightWidth);

  const std::string title =
      std::string("Gait") + (doc.dirty() ? " (unsaved changes)" : "") + "###gait";
  // The frame is cleared to the panels' colour: backgrounds only where panels overlap, and no
  // drawing of a panel the replay panel covers (measured: docs/performance.md).
  cover_.plan({title, "3D view", "Deviation", "Trust", "Replay"});
  auto begin = [&](const std::string& name, bool* open = nullptr) {
    return ImGui::Begin(name.c_str(), open, fixed | cover_.background_flags(name));
  };

  ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(kLeftWidth, body_h), ImGuiCond_FirstUseEver);
  if (!cover_.hidden(title)) {
    if (begin(title)) {
      file_panel(c);
      ImGui::Separator();
      gait_editor_panel(c);
    }
    ImGui::End();
  }

  ImGui::SetNextWindowPos(ImVec2(kLeftWidth, 0), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(centre_w, body_h * 0.52f), ImGuiCond_FirstUseEver);
  if (!cover_.hidden("3D view")) {
    if (begin("3D view")) {
      snake_view_panel(c);
    }
    ImGui::End();
  }

  ImGui::SetNextWindowPos(ImVec2(kLeftWidth, body_h * 0.52f), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(centre_w, body_h * 0.48f), ImGuiCond_FirstUseEver);
  if (!cover_.hidden("Deviation")) {
    if (begin("Deviation")) {
      deviation_panel(c);
    }
    ImGui::End();
  }

  ImGui::SetNextWindowPos(ImVec2(kLeftWidth + centre_w, 0), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(kRightWidth, body_h), ImGuiCond_FirstUseEver);
  if (!cover_.hidden("Trust")) {
    if (begin("Trust")) {
      if (ImGui::BeginTabBar("##right")) {
        if (ImGui::BeginTabItem("Trust")) {
          trust_panel(c);
          ImGui::EndTabItem();
        }
        const bool bring = std::exchange(view.show_timing_tab, false);
        if (ImGui::BeginTabItem("Gait timing", nullptr,
                                bring ? ImGuiTabItemFlags_SetSelected : 0)) {
          timing_panel(c);
          ImGui::EndTabItem();
        }
        ImGui::EndTabBar();
      }
    }
    ImGui::End();
  }

  // The replay panel covers the 3D view and the plot; the gait and its trust rule stay in reach.
  if (replay.open) {
    ImGui::SetNextWindowPos(ImVec2(kLeftWidth, 0), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(display.x - kLeftWidth, body_h), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowBgAlpha(1.0f);  // where it has one: the panels under it must not show
    if (begin("Replay", &replay.open)) {
      replay.draw(table, doc.revision(), doc.gait().temporal_freq_rad_s, status);
    }
    ImGui::End();
  }

  status_bar(c);
  unsaved_changes_dialog(c);
}

}  // namespace gaittrust::gui
