#include "gui/parameter_widgets.hpp"

#include <imgui.h>

#include <algorithm>
#include <map>
#include <string>

#include "gui/item_tooltip.hpp"
#include "gui/panels/panels.hpp"

namespace gaittrust::gui {

namespace {

// When the slider being dragged was grabbed (one ImGui item is active at a time). Every edit of
// one drag carries that time, so the drag is one undo step however slowly its frames come.
double g_drag_started_s = 0.0;

// The registry's description, key and valid range with its unit: the same for the whole run, so
// built once per parameter.
const std::string& slider_tooltip(const ParameterDef& def) {
  static std::map<std::string_view, std::string> cache;
  auto [it, fresh] = cache.try_emplace(def.key);
  if (fresh) {
    std::string range = def.expected();  // "expected a number in [0, 1]" -> "a number in [0, 1]"
    if (range.rfind("expected ", 0) == 0) {
      range.erase(0, 9);
    }
    it->second = std::string(def.description) + "\n" + std::string(def.key) + ": " + range +
                 " (Ctrl+click to type a value)";
  }
  return it->second;
}

}  // namespace

float slider_label_room() {
  static const ImFont* font = nullptr;
  static float size = -1.0f, room = 0.0f;
  if (ImGui::GetFont() != font || ImGui::GetFontSize() != size) {
    font = ImGui::GetFont();
    size = ImGui::GetFontSize();
    float widest = ImGui::CalcTextSize("first joint").x;
    for (const auto* defs : {&gait_parameters(), &rule_parameters()}) {
      for (const ParameterDef& def : *defs) {
        widest = std::max(widest, ImGui::CalcTextSize(std::string(def.label).c_str()).x);
      }
    }
    room = widest + ImGui::GetStyle().ItemInnerSpacing.x;
  }
  return room;
}

void parameter_slider(PanelContext& c, const ParameterDef& def) {
  const Document& doc = c.wb.doc;
  const std::string key(def.key), label(def.label), format(def.slider_format);
  double v = doc.value(key);
  ImGui::SetNextItemWidth(-slider_label_room());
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
  note_item(c, key);
  item_tooltip(slider_tooltip(def));
  if (ImGui::IsItemActivated()) {
    g_drag_started_s = c.now_s;
  }
  if (changed) {
    const double stamp = ImGui::IsItemActive() ? g_drag_started_s : c.now_s;
    c.actions.push(action::SetValue{key, v, stamp, ""});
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
