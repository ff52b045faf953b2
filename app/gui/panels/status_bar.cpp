#include <imgui.h>

#include "gui/panels/panels.hpp"

namespace gaittrust::gui {

void status_bar(PanelContext& c, bool background) {
  const Workbench& wb = c.wb;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float h = status_bar_height(wb);
  ImGui::SetNextWindowPos(ImVec2(0, display.y - h));
  ImGui::SetNextWindowSize(ImVec2(display.x, h));
  // Over nothing but the frame's clear colour, which is this window's background, drawing it
  // again would only cost its pixels (docs/performance.md): then a clear colour (not
  // NoBackground, which would drop the border too).
  ImGui::PushStyleColor(ImGuiCol_WindowBg,
                        background ? ImGui::GetColorU32(ImGuiCol_WindowBg) : IM_COL32(0, 0, 0, 0));
  ImGui::Begin("##status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus);
  ImGui::PopStyleColor();
  ImGui::Text("curve: %d joints x %d samples in %.3f ms  |  frame %.1f ms  |  %s%s",
              wb.doc.gait().robot.joints, wb.curve.samples, wb.curve_compute_ms, wb.last_frame_ms,
              wb.doc.dirty() ? "unsaved changes  |  " : "", wb.status.c_str());
  if (ImGui::IsWindowHovered() && !wb.status.empty()) {
    ImGui::SetTooltip("%s", wb.status.c_str());  // a long message cut off at the window's edge
  }
  ImGui::End();
}

void message_window(PanelContext& c) {
  const Workbench& wb = c.wb;
  if (wb.message.empty()) {
    return;
  }
  // Not modal: the workbench stays usable; Escape, OK or the close button dismiss it.
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.25f), ImGuiCond_Appearing,
                          ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(display.x * 0.8f, display.y * 0.6f));
  bool open = true;
  if (ImGui::Begin("Error###message", &open,
                   ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse |
                       ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::PushTextWrapPos(display.x * 0.75f);
    ImGui::TextUnformatted(wb.message.c_str());
    ImGui::PopTextWrapPos();
    if (ImGui::Button("OK")) {
      open = false;
    }
    note_item(c, "message OK");
    if (ImGui::IsWindowFocused() && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
      open = false;
    }
  }
  ImGui::End();
  if (!open) {
    c.actions.push(action::DismissMessage{});
  }
}

}  // namespace gaittrust::gui
