#include <imgui.h>

#include "gui/panels.hpp"

namespace gaittrust::gui {

void unsaved_changes_dialog(PanelContext& c) {
  using Choice = action::AnswerUnsaved::Choice;
  const Workbench& wb = c.wb;
  const char* title = "Unsaved changes";
  // Open while the workbench asks (again after a failed save); an answer closes it at once, the
  // action applies at the start of the next frame.
  if (wb.asking_about_unsaved_changes() && !ImGui::IsPopupOpen(title)) {
    ImGui::OpenPopup(title);
  }
  if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    return;
  }
  ImGui::Text("The gait has unsaved changes%s.",
              wb.doc.path().empty() ? "" : (" to " + wb.doc.path()).c_str());
  ImGui::TextUnformatted(wb.pending() == Workbench::Pending::quit ? "Save them before quitting?"
                         : wb.pending() == Workbench::Pending::new_document
                             ? "Save them before starting a new gait?"
                             : "Save them before opening another file?");
  auto answer = [&](Choice choice) {
    c.actions.push(action::AnswerUnsaved{choice});
    ImGui::CloseCurrentPopup();
  };
  if (ImGui::Button("Save")) {
    answer(Choice::save);
  }
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("%s", wb.doc.path().empty()
                                ? "The gait has no file yet: asks for one, then goes on"
                                : wb.doc.path().c_str());
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard changes")) {
    answer(Choice::discard);
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) {
    answer(Choice::cancel);
  }
  ImGui::EndPopup();
}

}  // namespace gaittrust::gui
