#include <imgui.h>

#include <functional>

#include "gui/panels/panels.hpp"

namespace gaittrust::gui {

namespace {

using Choice = action::AnswerUnsaved::Choice;

// At start: the last session ended with unsaved changes and the command line names a file. Every
// answer keeps or asks about the changes; none loses them silently.
void recovered_edit_question(PanelContext& c, const std::function<void(Choice)>& answer) {
  const Workbench& wb = c.wb;
  const std::string& file = wb.pending_path();
  ImGui::Text("The last session ended with unsaved changes to %s.",
              wb.doc.path().empty() ? "an untitled gait" : wb.doc.path().c_str());
  ImGui::Text("They are shown now; %s is not open yet.", file.c_str());
  if (ImGui::Button("Restore them")) {
    answer(Choice::cancel);
  }
  note_item(c, "unsaved Restore");
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("Go on with the changes (Escape); open %s later with File > Open",
                      file.c_str());
  }
  ImGui::SameLine();
  if (ImGui::Button("Keep them in a recovery file, open the new file")) {
    answer(Choice::keep_recovery_file);
  }
  note_item(c, "unsaved Keep");
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("A session file in the config folder's recovered/, listed in Open recent");
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard them, open the new file")) {
    answer(Choice::discard);
  }
  note_item(c, "unsaved Discard");
}

}  // namespace

void unsaved_changes_dialog(PanelContext& c) {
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
  auto answer = [&](Choice choice) {
    c.actions.push(action::AnswerUnsaved{choice});
    ImGui::CloseCurrentPopup();
  };
  // Escape is Cancel (for the recovered changes: Restore, which loses nothing either).
  const bool escape = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false);
  if (wb.pending() == Workbench::Pending::recovered_edit) {
    recovered_edit_question(c, answer);
    if (escape) {
      answer(Choice::cancel);
    }
    ImGui::EndPopup();
    return;
  }
  ImGui::Text("The gait has unsaved changes%s.",
              wb.doc.path().empty() ? "" : (" to " + wb.doc.path()).c_str());
  ImGui::TextUnformatted(wb.pending() == Workbench::Pending::quit ? "Save them before quitting?"
                         : wb.pending() == Workbench::Pending::new_document
                             ? "Save them before starting a new gait?"
                             : "Save them before opening another file?");
  if (ImGui::Button("Save")) {
    answer(Choice::save);
  }
  note_item(c, "unsaved Save");
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("%s", wb.doc.path().empty()
                                ? "The gait has no file yet: asks for one, then goes on"
                                : wb.doc.path().c_str());
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard changes")) {
    answer(Choice::discard);
  }
  note_item(c, "unsaved Discard");
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || escape) {
    answer(Choice::cancel);
  }
  note_item(c, "unsaved Cancel");
  ImGui::EndPopup();
}

}  // namespace gaittrust::gui
