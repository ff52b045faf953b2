#include <imgui.h>
#include <imgui_stdlib.h>

#include "gui/item_tooltip.hpp"
#include "gui/panels/panels.hpp"

namespace gaittrust::gui {

// The typed path, which always works, beside File > Open and the desktop's chooser ("...").
void file_panel(PanelContext& c) {
  const Document& doc = c.wb.doc;
  const float browse_w = ImGui::GetFrameHeight() * 1.6f;
  ImGui::SetNextItemWidth(-browse_w - ImGui::GetStyle().ItemSpacing.x);
  ImGui::InputTextWithHint("##path", "gait file path", &c.fields.gait_path);
  item_tooltip("The file Open reads and Save / Save as write (a gait file or, to open, a session)");
  ImGui::SameLine();
  if (ImGui::Button("...", ImVec2(browse_w, 0))) {
    c.actions.push(action::ChooseFile{FilePurpose::open});
  }
  item_tooltip("Choose a file to open (Ctrl+O)");
  if (ImGui::Button("Open")) {
    c.actions.push(action::Open{c.fields.gait_path});
  }
  item_tooltip("Open the typed path (asks first about unsaved changes)");
  ImGui::SameLine();
  if (ImGui::Button("Save")) {
    c.actions.push(action::Save{c.fields.gait_path});
  }
  item_tooltip("Save to the gait's file, or to the typed path if it has none yet (Ctrl+S)");
  ImGui::SameLine();
  if (ImGui::Button("Save as")) {
    c.actions.push(action::SaveAs{c.fields.gait_path});
  }
  item_tooltip("Save to the typed path (atomically: a temporary file, then a rename)");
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
  item_tooltip("The last ten files opened or saved");
  // Wrapped: a long path would run off the panel's edge.
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
  ImGui::TextWrapped("%s%s", doc.path().empty() ? "(not saved yet)" : doc.path().c_str(),
                     doc.dirty() ? "  *" : "");
  ImGui::PopStyleColor();
  bool replay_open = c.replay_open;
  if (ImGui::Checkbox("SLAM replay panel", &replay_open)) {
    c.actions.push(action::ShowPanel{Panel::replay, replay_open});
    if (replay_open) {
      ImGui::SetWindowFocus("Replay");
    }
  }
  item_tooltip("Review a SLAM run gated by this trust rule (also Replay in the menu bar)");
}

}  // namespace gaittrust::gui
