#include <imgui.h>

#include "gui/panels/panels.hpp"
#include "gui/platform/key_codes.hpp"

namespace gaittrust::gui {

namespace {

bool pressed(int key) {
  return key >= 0 && ImGui::IsKeyPressed(key, false);
}
bool pressed_repeating(int key) {
  return key >= 0 && ImGui::IsKeyPressed(key, true);
}
int named(ImGuiKey key) {
  return ImGui::GetKeyIndex(key);
}
int named(platform::Key key) {
  return platform::key_index(key);
}

}  // namespace

const std::vector<ShortcutInfo>& shortcut_list() {
  static const std::vector<ShortcutInfo> list{
      {"Ctrl+O", "Open a gait file or a session"},
      {"Ctrl+S", "Save the gait (asks for a file the first time)"},
      {"Ctrl+Shift+S", "Save the gait as"},
      {"Ctrl+E", "Export the trust table to the Trust panel's path and format"},
      {"Ctrl+Q", "Quit (asks first when there are unsaved changes)"},
      {"Ctrl+Z", "Undo"},
      {"Ctrl+Shift+Z, Ctrl+Y", "Redo"},
      {"Space", "Play / pause"},
      {"Left, Right", "Phase back / forward by 0.01 cycle (with Shift: one curve sample)"},
      {"Home, End", "Phase to the start / the last sample of the cycle"},
      {"F1", "This list of shortcuts"},
      {"Ctrl+click a slider", "Type an exact value"},
  };
  return list;
}

void keyboard_shortcuts(PanelContext& c) {
  const ImGuiIO& io = ImGui::GetIO();
  const Workbench& wb = c.wb;
  // Typing in a field (its own undo and cursor keys) or answering a dialog: no shortcuts.
  if (io.WantTextInput || wb.dialog.asking() || wb.asking_about_unsaved_changes()) {
    return;
  }
  auto push = [&](Action a) { c.actions.push(std::move(a)); };
  if (io.KeyCtrl) {
    const bool z = pressed(named(ImGuiKey_Z));
    if ((z && io.KeyShift) || pressed(named(ImGuiKey_Y))) {
      push(action::Redo{});
    } else if (z) {
      push(action::Undo{});
    } else if (pressed(named(platform::Key::o))) {
      push(action::ChooseFile{FilePurpose::open});
    } else if (pressed(named(platform::Key::s))) {
      if (io.KeyShift || wb.doc.path().empty()) {
        push(action::ChooseFile{FilePurpose::save_as});
      } else {
        push(action::Save{wb.doc.path()});
      }
    } else if (pressed(named(platform::Key::e))) {
      push(action::ExportTrust{c.fields.export_path, c.fields.export_format});
    } else if (pressed(named(platform::Key::q))) {
      push(action::Quit{});
    }
    return;
  }
  if (pressed(named(platform::Key::f1))) {
    push(action::ShowHelp{action::HelpWindow::shortcuts, !wb.show_shortcuts});
  }
  // Space and the arrows would also move a slider being dragged: not while one is.
  if (ImGui::IsAnyItemActive()) {
    return;
  }
  const int samples = std::max(1, wb.curve.samples);
  const double step = io.KeyShift ? 1.0 / samples : 0.01;
  if (pressed(named(ImGuiKey_Space))) {
    push(action::TogglePlay{});
  }
  if (pressed_repeating(named(ImGuiKey_LeftArrow))) {
    push(action::StepPhase{-step});
  }
  if (pressed_repeating(named(ImGuiKey_RightArrow))) {
    push(action::StepPhase{step});
  }
  if (pressed(named(ImGuiKey_Home))) {
    push(action::SetPhase{0.0});
  }
  if (pressed(named(ImGuiKey_End))) {
    push(action::SetPhase{static_cast<double>(samples - 1) / samples});
  }
}

}  // namespace gaittrust::gui
