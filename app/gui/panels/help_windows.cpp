#include <imgui.h>

#include <gaittrust/version.hpp>

#include "gui/panels/panels.hpp"

namespace gaittrust::gui {

namespace {

void shortcuts_window(PanelContext& c) {
  if (!c.wb.show_shortcuts) {
    return;
  }
  bool open = true;
  ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetFrameHeight() * 3),
                          ImGuiCond_Appearing, ImVec2(0.5f, 0.0f));
  if (ImGui::Begin("Keyboard shortcuts", &open,
                   ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse)) {
    if (ImGui::BeginTable("##keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
      for (const ShortcutInfo& s : shortcut_list()) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(s.keys);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(s.what);
      }
      ImGui::EndTable();
    }
    ImGui::TextDisabled("Not while typing in a field, nor while a dialog asks.");
  }
  ImGui::End();
  if (!open) {
    c.actions.push(action::ShowHelp{action::HelpWindow::shortcuts, false});
  }
}

void path_line(const char* what, const std::string& path) {
  ImGui::Text("%s:", what);
  ImGui::SameLine();
  ImGui::TextDisabled("%s", path.empty() ? "(none)" : path.c_str());
}

void about_window(PanelContext& c) {
  if (!c.wb.show_about) {
    return;
  }
  bool open = true;
  ImGui::SetNextWindowPos(
      ImVec2(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.3f),
      ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (ImGui::Begin("About gaittrust", &open,
                   ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse)) {
    ImGui::Text("gaittrust %s: gait design workbench", kVersion);
    ImGui::TextDisabled("Trust functions for cameras on snake robots, from the head's deviation");
    ImGui::Separator();
    const DataPaths& d = c.wb.data_paths;
    path_line("configuration", d.config_dir);
    path_line("last session", d.session_file);
    path_line("window layout", d.layout_file);
    path_line("font", d.font_file.empty() ? std::string("ImGui's built-in font") : d.font_file);
    path_line("file chooser",
              c.wb.dialog.chooser ? chooser_name(*c.wb.dialog.chooser) : "chosen at the first use");
    ImGui::TextDisabled("Presets are built in; their files are in assets/gaits/ of the source.");
  }
  ImGui::End();
  if (!open) {
    c.actions.push(action::ShowHelp{action::HelpWindow::about, false});
  }
}

}  // namespace

void help_windows(PanelContext& c) {
  shortcuts_window(c);
  about_window(c);
}

}  // namespace gaittrust::gui
