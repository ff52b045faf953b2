#include <imgui.h>

#include "gui/panels.hpp"

namespace gaittrust::gui {

void keyboard_shortcuts(PanelContext& c) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) {
    return;  // typing in a field: its own undo
  }
  const bool z = io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Z), false);
  const bool y = io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Y), false);
  if (z && !io.KeyShift) {
    c.actions.push(action::Undo{});
  } else if ((z && io.KeyShift) || y) {
    c.actions.push(action::Redo{});
  }
}

}  // namespace gaittrust::gui
