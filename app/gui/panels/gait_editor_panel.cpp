#include <imgui.h>

#include <gaittrust/model/parameter_registry.hpp>
#include <gaittrust/model/presets.hpp>
#include <string>

#include "gui/item_tooltip.hpp"
#include "gui/panels/panels.hpp"
#include "gui/parameter_widgets.hpp"
#include "gui/row_layout.hpp"

namespace gaittrust::gui {

namespace {

// The section of the editor a parameter goes in: the first part of its key path (robot, lateral,
// dorsal), or the gait's own timing for top-level keys.
std::string section_of(const ParameterDef& def) {
  const auto dot = def.key.find('.');
  return dot == std::string_view::npos ? "timing" : std::string(def.key.substr(0, dot));
}

std::string title_of(std::string section) {
  section[0] = static_cast<char>(section[0] - 'a' + 'A');
  return section;
}

// The first joint's wave is a choice, not a number: the registry has no row for it.
void first_joint_combo(PanelContext& c) {
  const Gait& g = c.wb.doc.gait();
  int first = g.robot.first_joint == WaveKind::lateral ? 0 : 1;
  ImGui::SetNextItemWidth(-slider_label_room());  // as the sliders below
  if (ImGui::Combo("first joint", &first, "lateral\0dorsal\0")) {
    Gait next = g;
    next.robot.first_joint = first == 0 ? WaveKind::lateral : WaveKind::dorsal;
    c.actions.push(action::SetGait{std::move(next)});
  }
  item_tooltip("The wave that drives the first joint; the joints alternate lateral and dorsal");
}

void preset_and_history(PanelContext& c) {
  const Document& doc = c.wb.doc;
  const Gait& g = doc.gait();
  // Room on its row for its label and the Reset button.
  const ImGuiStyle& style = ImGui::GetStyle();
  ImGui::SetNextItemWidth(-(text_width("preset") + style.ItemInnerSpacing.x + style.ItemSpacing.x +
                            button_width("Reset")));
  if (ImGui::BeginCombo("preset", g.name.c_str())) {
    for (const Gait& p : presets()) {
      if (ImGui::Selectable(p.name.c_str(), p.name == g.name)) {
        c.actions.push(action::SetGait{p});
      }
      if (ImGui::IsItemHovered()) {
        ImGui::SetTooltip("%s", p.description.c_str());
      }
    }
    ImGui::EndCombo();
  }
  item_tooltip(
      "One of the shipped gaits (hover an entry for its source); choosing one replaces "
      "the gait, one undo step");
  ImGui::SameLine();
  const auto preset = find_preset(g.name);
  ImGui::BeginDisabled(!preset || *preset == g);
  if (ImGui::Button("Reset")) {
    c.actions.push(action::ResetToPreset{});
  }
  ImGui::EndDisabled();
  item_tooltip(!preset ? "The gait's name is not a preset's: nothing to reset to"
                       : "Every value back to the preset of the gait's name (one undo step)");
  ImGui::BeginDisabled(!doc.can_undo());
  if (ImGui::Button("Undo")) {
    c.actions.push(action::Undo{});
  }
  ImGui::EndDisabled();
  item_tooltip("Undo the last edit (Ctrl+Z); a slider drag is one step");
  ImGui::SameLine();
  ImGui::BeginDisabled(!doc.can_redo());
  if (ImGui::Button("Redo")) {
    c.actions.push(action::Redo{});
  }
  ImGui::EndDisabled();
  item_tooltip("Redo the edit undone last (Ctrl+Shift+Z or Ctrl+Y)");
  same_line_if_fits(text_width("Ctrl+Z, Ctrl+Shift+Z"));
  ImGui::TextDisabled("Ctrl+Z, Ctrl+Shift+Z");
}

}  // namespace

void gait_editor_panel(PanelContext& c) {
  preset_and_history(c);
  // One collapsible section per key group, in the registry's (the gait file's) order.
  std::string section;
  bool open = false;
  for (const ParameterDef& def : gait_parameters()) {
    if (section_of(def) != section) {
      if (open) {
        ImGui::PopID();
      }
      section = section_of(def);
      open = ImGui::CollapsingHeader(title_of(section).c_str(), ImGuiTreeNodeFlags_DefaultOpen);
      if (open) {
        ImGui::PushID(section.c_str());
        if (section == "robot") {
          first_joint_combo(c);
        }
      }
    }
    if (open) {
      parameter_slider(c, def);
    }
  }
  if (open) {
    ImGui::PopID();
  }
}

}  // namespace gaittrust::gui
