#pragma once
// The workbench's panels, one file each. A panel reads the workbench (the document and what is
// derived from it) read-only, changes only its own widget state (view, timing, typed fields)
// directly, and queues everything that changes the document or touches a file as an Action.
#include <imgui.h>

#include <algorithm>
#include <string>
#include <vector>

#include "gui/workbench.hpp"

namespace gaittrust::gui {

// The status bar's height: a line of text in the window's padding, and no less than ImGui's
// least window height (which it would take anyway, running off the display); the panels above it
// share the rest of the window. From the current style and font (built at the layout scale).
inline float status_bar_height(const Workbench&) {
  const ImGuiStyle& style = ImGui::GetStyle();
  return std::max(ImGui::GetFontSize() + 2.0f * style.WindowPadding.y, style.WindowMinSize.y);
}

struct PanelContext {
  const Workbench& wb;
  ViewState& view;
  FieldState& fields;
  bool& replay_open;
  DrawnFrame& drawn;
  ActionQueue& actions;
  double now_s = 0.0;  // stamps value edits (a slider drag merges into one undo step)
};

// Records where the last item was drawn under `name` (DrawnFrame::items).
inline void note_item(PanelContext& c, const std::string& name) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  c.drawn.items[name] = {a.x, a.y, b.x, b.y};
}

// Open, save, recent files; the replay panel switch (gui/panels/file_panel.cpp).
void file_panel(PanelContext& c);
// Preset, reset, undo/redo and one slider per gait parameter (gui/panels/gait_editor_panel.cpp).
void gait_editor_panel(PanelContext& c);
// The snake in 3D with the most aligned and most deviated ghosts (gui/panels/snake_view_panel.cpp).
void snake_view_panel(PanelContext& c);
// The Locomotion readout, Play physics and its timing switch, above the 3D view
// (gui/panels/locomotion_panel.cpp).
void locomotion_readout(PanelContext& c);
// Playback controls and the deviation plot with its draggable threshold
// (gui/panels/deviation_panel.cpp).
void deviation_panel(PanelContext& c);
// The trust rule, its intervals, export and overlay (gui/panels/trust_panel.cpp).
void trust_panel(PanelContext& c);
// Gait timing: the designed warp (or a dwell factor), its cost, plots against time and export
// (gui/panels/timing_panel.cpp).
void timing_panel(PanelContext& c);
// Optimise: `gaittrust optimize`'s search from the current gait in the background, its front
// plotted live; a point clicked loads its gait (gui/panels/optimize_panel.cpp).
void optimize_panel(PanelContext& c);
// The bottom line: curve cost, frame time, unsaved state, last message (gui/panels/status_bar.cpp);
// `background` false where nothing lies below it (PanelCover): the clear colour shows instead.
void status_bar(PanelContext& c, bool background);
// Save / discard / cancel when quitting or opening over unsaved changes
// (gui/panels/unsaved_dialog.cpp).
void unsaved_changes_dialog(PanelContext& c);
// Keyboard shortcuts as actions (gui/shortcuts.cpp).
void keyboard_shortcuts(PanelContext& c);
// The keys, as Help > Keyboard shortcuts and the user guide list them (gui/shortcuts.cpp).
struct ShortcutInfo {
  const char* keys;
  const char* what;
};
const std::vector<ShortcutInfo>& shortcut_list();
// File, Edit, View, Replay, Help; returns the bar's height (gui/panels/menu_bar.cpp).
float main_menu_bar(PanelContext& c);
// Help > Keyboard shortcuts and Help > About (gui/panels/help_windows.cpp).
void help_windows(PanelContext& c);
// The last error, naming its file and line, until dismissed (gui/panels/status_bar.cpp).
void message_window(PanelContext& c);

}  // namespace gaittrust::gui
