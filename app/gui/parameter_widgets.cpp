#include "gui/parameter_widgets.hpp"

#include <imgui.h>

#include <string>

namespace gaittrust::gui {

void parameter_slider(PanelContext& c, const ParameterDef& def) {
  const Document& doc = c.wb.doc;
  const std::string key(def.key), label(def.label), format(def.slider_format);
  double v = doc.value(key);
  ImGui::SetNextItemWidth(-150);
  bool changed = false;
  if (def.is_integer) {
    int i = static_cast<int>(v);
    changed = ImGui::SliderInt(label.c_str(), &i, static_cast<int>(def.slider_min),
                               static_cast<int>(def.slider_max));
    v = i;
  } else {
    changed = ImGui::SliderScalar(label.c_str(), ImGuiDataType_Double, &v, &def.slider_min,
                                  &def.slider_max, format.c_str());
  }
  if (ImGui::IsItemHovered()) {
    std::string range = def.expected();  // "expected a number in [0, 1]" -> "a number in [0, 1]"
    if (range.rfind("expected ", 0) == 0) {
      range.erase(0, 9);
    }
    ImGui::SetTooltip("%.*s\n%s: %s (Ctrl+click to type a value)",
                      static_cast<int>(def.description.size()), def.description.data(), key.c_str(),
                      range.c_str());
  }
  if (changed) {
    c.actions.push(action::SetValue{key, v, c.now_s, ""});
  }
}

const ParameterDef* sole_parameter_of(TrustRuleKind kind) {
  const ParameterDef* found = nullptr;
  for (const ParameterDef& def : rule_parameters()) {
    if (def.rule_kind == kind) {
      if (found) {
        return nullptr;
      }
      found = &def;
    }
  }
  return found;
}

}  // namespace gaittrust::gui
