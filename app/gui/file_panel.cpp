#include <imgui.h>
#include <imgui_stdlib.h>

#include "gui/panels.hpp"

namespace gaittrust::gui {

void file_panel(PanelContext& c) {
  const Document& doc = c.wb.doc;
  ImGui::SetNextItemWidth(-1);
  ImGui::InputTextWithHint("##path", "gait file path", &c.fields.gait_path);
  if (ImGui::Button("Open")) {
    c.actions.push(action::Open{c.fields.gait_path});
  }
  ImGui::SameLine();
  if (ImGui::Button("Save")) {
    c.actions.push(action::Save{c.fields.gait_path});
  }
  ImGui::SameLine();
  if (ImGui::Button("Save as")) {
    c.actions.push(action::SaveAs{c.fields.gait_path});
  }
  ImGui::SameLine();
  if (ImGui::BeginCombo("##recent", "Recent",
                        ImGuiComboFlags_NoPreview | ImGuiComboFlags_PopupAlignLeft)) {
    for (const auto& r : doc.recent_files()) {
      if (ImGui::Selectable(r.c_str())) {
        c.fields.gait_path = r;
        c.actions.push(action::Open{r});
      }
    }
    if (doc.recent_files().empty()) {
      ImGui::TextDisabled("no recent files");
    }
    ImGui::EndCombo();
  }
  ImGui::TextDisabled("%s%s", doc.path().empty() ? "(not saved yet)" : doc.path().c_str(),
                      doc.dirty() ? "  *" : "");
  if (ImGui::Checkbox("SLAM replay panel", &c.replay_open) && c.replay_open) {
    ImGui::SetWindowFocus("Replay");
  }
}

}  // namespace gaittrust::gui
