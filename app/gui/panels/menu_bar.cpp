// The main menu bar. Every item queues the action its shortcut or panel button queues, so menus,
// keys and tests share one path; items that cannot apply now are disabled, with a tooltip saying
// why where it is not plain.
#include <imgui.h>

#include <cstdio>
#include <gaittrust/model/presets.hpp>
#include <string>
#include <utility>

#include "gui/item_tooltip.hpp"
#include "gui/panels/panels.hpp"

namespace gaittrust::gui {

namespace {

// A menu item that queues `a` when chosen; its place is recorded for the tests' real clicks.
bool item(PanelContext& c, const char* label, const char* keys, Action a, bool enabled = true,
          const char* tip = nullptr) {
  const bool chosen = ImGui::MenuItem(label, keys, false, enabled);
  note_item(c, label);
  if (tip) {
    item_tooltip(tip);
  }
  if (chosen) {
    c.actions.push(std::move(a));
  }
  return chosen;
}

bool begin_menu(PanelContext& c, const char* label) {
  const bool open = ImGui::BeginMenu(label);
  note_item(c, label);
  // Escape closes an open menu (with its parents), as on every desktop; ImGui 1.86 does so only
  // with keyboard navigation, which would also take the arrows and Space from the shortcuts.
  if (open && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) {
    ImGui::CloseCurrentPopup();
  }
  return open;
}

void save_item(PanelContext& c) {
  const Document& doc = c.wb.doc;
  if (doc.path().empty()) {
    item(c, "Save", "Ctrl+S", action::ChooseFile{FilePurpose::save_as}, true,
         "The gait has no file yet: asks for one");
  } else {
    item(c, "Save", "Ctrl+S", action::Save{doc.path()}, true, doc.path().c_str());
  }
}

void file_menu(PanelContext& c) {
  if (!begin_menu(c, "File")) {
    return;
  }
  const Document& doc = c.wb.doc;
  if (begin_menu(c, "New from preset")) {
    for (const Gait& p : presets()) {
      item(c, p.name.c_str(), nullptr, action::NewFromPreset{p.name}, true, p.description.c_str());
    }
    ImGui::EndMenu();
  }
  item_tooltip("A new, unsaved gait holding a preset (asks first about unsaved changes)");
  item(c, "Open...", "Ctrl+O", action::ChooseFile{FilePurpose::open}, true,
       "A gait file (*.gait.json) or a session (*.session.json)");
  if (begin_menu(c, "Open recent")) {
    for (const auto& r : doc.recent_files()) {
      item(c, r.c_str(), nullptr, action::Open{r});
    }
    if (doc.recent_files().empty()) {
      ImGui::MenuItem("no recent files", nullptr, false, false);
    }
    ImGui::EndMenu();
  }
  ImGui::Separator();
  save_item(c);
  item(c, "Save as...", "Ctrl+Shift+S", action::ChooseFile{FilePurpose::save_as}, true,
       "Asks for a file and saves there; later saves go to it");
  ImGui::Separator();
  item(c, "Export trust table...", nullptr, action::ChooseFile{FilePurpose::export_trust}, true,
       "The trust table exactly as `gaittrust trust` writes it; the format by the extension "
       "(.json, .csv, .yaml, .hpp)");
  const std::string quick = "Export trust table to " + c.fields.export_path;
  item(c, quick.c_str(), "Ctrl+E",
       action::ExportTrust{c.fields.export_path, c.fields.export_format},
       !c.fields.export_path.empty(), "The Trust panel's path and format");
  item(c, "Export figure...", nullptr, action::ChooseFile{FilePurpose::export_figure}, true,
       "The 3D view at the current phase and the deviation plot as a 1200x800 PNG, as "
       "`gaittrust render` draws them");
  item(c, "Export curve CSV...", nullptr, action::ChooseFile{FilePurpose::export_curve_csv}, true,
       "phase, deviation_deg, angular_speed_deg_s at the rule's samples, as `gaittrust curve` "
       "writes them");
  item(c, "Overlay a trust table...", nullptr, action::ChooseFile{FilePurpose::load_overlay}, true,
       "Draws a table file in purple over the plot, to compare");
  item(c, "Overlay a recorded curve...", nullptr,
       action::ChooseFile{FilePurpose::load_recorded_curve}, true,
       "A curve CSV (gaittrust curve --recording) drawn in orange over the deviation plot: its "
       "mean deviation and the band from its min to its max over the recorded cycles");
  item(c, "Open robot...", nullptr, action::ChooseFile{FilePurpose::open_robot}, true,
       "Evaluates the gait on a URDF robot instead of the built-in chain (conventions.md 18): "
       "its joint count must be the gait's; the 3D view draws its links as segments");
  item(c, "Open joint log...", nullptr, action::ChooseFile{FilePurpose::open_joint_log}, true,
       "A joint-log CSV the robot recorded: its measured curve and band over the model curve (as "
       "`curve --joint-log --gait` computes it, on the current robot) and each joint's amplitude "
       "ratio and lag against the gait (as `gait fit --against` reports them)");
  item(c, "Use fitted gait", nullptr, action::UseFittedGait{}, c.wb.joint_log.has_value(),
       "Replaces the gait by the one fitted to the joint log (one undo step: Ctrl+Z restores)");
  item(c, "Use the built-in chain", nullptr, action::ClearRobot{}, c.wb.robot != nullptr,
       c.wb.robot ? ("Forget the robot " + c.wb.robot_path).c_str() : "No robot is open");
  item(c, "Clear the recorded curve", nullptr, action::ClearRecordedCurve{},
       c.wb.recorded_curve.has_value(), "Removes the recorded curve from the plot");
  ImGui::Separator();
  item(c, "Quit", "Ctrl+Q", action::Quit{}, true, "Asks first when the gait has unsaved changes");
  ImGui::EndMenu();
}

void edit_menu(PanelContext& c) {
  if (!begin_menu(c, "Edit")) {
    return;
  }
  const Document& doc = c.wb.doc;
  item(c, "Undo", "Ctrl+Z", action::Undo{}, doc.can_undo());
  item(c, "Redo", "Ctrl+Shift+Z", action::Redo{}, doc.can_redo());
  ImGui::Separator();
  const auto preset = find_preset(doc.gait().name);
  item(c, "Reset to preset", nullptr, action::ResetToPreset{}, preset && !(*preset == doc.gait()),
       "The gait back to the preset of its name (one undo step)");
  ImGui::EndMenu();
}

void panel_item(PanelContext& c, const char* label, Panel panel, bool shown) {
  const bool was = shown;
  if (ImGui::MenuItem(label, nullptr, &shown)) {
    c.actions.push(action::ShowPanel{panel, !was});
  }
  note_item(c, label);
}

void view_menu(PanelContext& c) {
  if (!begin_menu(c, "View")) {
    return;
  }
  const Workbench& wb = c.wb;
  const PanelVisibility& p = wb.ui.panels;
  panel_item(c, "Gait panel", Panel::gait, p.gait);
  panel_item(c, "3D view", Panel::view3d, p.view3d);
  panel_item(c, "Deviation plot", Panel::deviation, p.deviation);
  panel_item(c, "Trust panel", Panel::trust, p.trust);
  panel_item(c, "Replay panel", Panel::replay, wb.replay.open);
  panel_item(c, "Status bar", Panel::status_bar, p.status_bar);
  ImGui::Separator();
  item(c, "Reset layout", nullptr, action::ResetLayout{}, true,
       "Every panel shown, at its default place and size");
  ImGui::Separator();
  if (begin_menu(c, "Theme")) {
    for (const auto& [label, theme] : {std::pair{"Dark", Theme::dark}, {"Light", Theme::light}}) {
      if (ImGui::MenuItem(label, nullptr, wb.ui.theme == theme)) {
        c.actions.push(action::SetTheme{theme});
      }
      note_item(c, label);
    }
    ImGui::EndMenu();
  }
  if (begin_menu(c, "UI scale")) {
    char label[64];
    std::snprintf(label, sizeof label, "Monitor's (%.0f %%)", 100.0 * wb.monitor_scale);
    if (ImGui::MenuItem(label, nullptr, wb.ui.ui_scale == 0.0)) {
      c.actions.push(action::SetUiScale{0.0});
    }
    note_item(c, "Monitor's");
    item_tooltip("Follow the window's content scale (HiDPI monitors, the desktop's text scale)");
    for (const double s : {1.0, 1.25, 1.5, 1.75, 2.0, 2.5, 3.0}) {
      std::snprintf(label, sizeof label, "%.0f %%", 100.0 * s);
      if (ImGui::MenuItem(label, nullptr, wb.ui.ui_scale == s)) {
        c.actions.push(action::SetUiScale{s});
      }
      note_item(c, label);
    }
    ImGui::EndMenu();
  }
  ImGui::EndMenu();
}

void replay_menu(PanelContext& c) {
  if (!begin_menu(c, "Replay")) {
    return;
  }
  item(c, "Open trajectory or graph...", nullptr, action::ChooseFile{FilePurpose::open_replay},
       true,
       "A TUM or KITTI trajectory or a g2o pose graph, gated by the Trust panel's rule; the phase "
       "from the panel's phase log, else from the gait's rate and t0");
  item(c, "Open simulation folder...", nullptr, action::ChooseFile{FilePurpose::open_replay_folder},
       true,
       "A folder written by `gaittrust simulate`: its two odometry runs, phase log and ground "
       "truth");
  const ReplayModel& model = c.wb.replay.model();
  const bool optimizable = c.wb.replay.loaded() && model.optimizable();
  const char* label = !optimizable        ? "Show optimised graphs"
                      : model.optimized() ? "Show optimised graphs"
                                          : "Show optimised graphs (optimising...)";
  if (ImGui::MenuItem(label, nullptr, optimizable && model.show_optimized(), optimizable)) {
    c.actions.push(action::ShowOptimizedReplay{!model.show_optimized()});
  }
  note_item(c, "Show optimised graphs");
  item_tooltip(optimizable
                   ? "A graph's two sides are optimised in the background on load and on every "
                     "re-gate (Ceres, g2o's chi2): drawn after optimisation, or as gated"
                   : "Only a g2o graph is optimised (open one first); a trajectory or a simulation "
                     "folder has no graph to optimise");
  ImGui::Separator();
  panel_item(c, "Replay panel", Panel::replay, c.wb.replay.open);
  ImGui::EndMenu();
}

void help_menu(PanelContext& c) {
  if (!begin_menu(c, "Help")) {
    return;
  }
  item(c, "Keyboard shortcuts", "F1",
       action::ShowHelp{action::HelpWindow::shortcuts, !c.wb.show_shortcuts});
  item(c, "About", nullptr, action::ShowHelp{action::HelpWindow::about, true}, true,
       "Version, configuration folder, session and layout files, font and file chooser");
  ImGui::EndMenu();
}

}  // namespace

float main_menu_bar(PanelContext& c) {
  // The bar's own colour covers its window: the window's background under it (the frame's
  // clear colour again) would only cost its pixels a second time (docs/performance.md).
  ImGui::PushStyleColor(ImGuiCol_WindowBg, IM_COL32(0, 0, 0, 0));
  const bool open = ImGui::BeginMainMenuBar();
  ImGui::PopStyleColor();
  if (!open) {
    return 0.0f;
  }
  const float height = ImGui::GetWindowSize().y;
  file_menu(c);
  edit_menu(c);
  view_menu(c);
  replay_menu(c);
  help_menu(c);
  ImGui::EndMainMenuBar();
  return height;
}

}  // namespace gaittrust::gui
