#include <imgui.h>
#include <imgui_internal.h>  // RenderTextEllipsis

#include <cstdio>
#include <string>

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
  char head[160];
  std::snprintf(head, sizeof head,
                "curve: %d joints x %d samples in %.3f ms  |  frame %.1f ms  |  %s",
                wb.doc.gait().robot.joints, wb.curve.samples, wb.curve_compute_ms, wb.last_frame_ms,
                wb.doc.dirty() ? "unsaved changes  |  " : "");
  const std::string line = head + wb.status;
  // A long message ends in "..." at the window's edge (the tooltip shows it whole): the line
  // never runs past the bar.
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const float w = ImGui::GetContentRegionAvail().x, line_h = ImGui::GetTextLineHeight();
  ImGui::RenderTextEllipsis(ImGui::GetWindowDrawList(), at, ImVec2(at.x + w, at.y + line_h),
                            at.x + w, at.x + w, line.data(), line.data() + line.size(), nullptr);
  ImGui::Dummy(ImVec2(w, line_h));
  if (ImGui::IsWindowHovered() && !wb.status.empty()) {
    ImGui::SetTooltip("%s", wb.status.c_str());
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
