#include <imgui.h>

#include "gui/panels.hpp"

namespace gaittrust::gui {

void status_bar(PanelContext& c) {
  const Workbench& wb = c.wb;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(0, display.y - kStatusBarHeight));
  ImGui::SetNextWindowSize(ImVec2(display.x, kStatusBarHeight));
  ImGui::Begin("##status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus);
  ImGui::Text("curve: %d joints x %d samples in %.3f ms  |  frame %.1f ms  |  %s%s",
              wb.doc.gait().robot.joints, wb.curve.samples, wb.curve_compute_ms, wb.last_frame_ms,
              wb.doc.dirty() ? "unsaved changes  |  " : "", wb.status.c_str());
  ImGui::End();
}

}  // namespace gaittrust::gui
