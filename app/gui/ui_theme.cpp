#include "gui/ui_theme.hpp"

#include <imgui.h>

#include <algorithm>
#include <gaittrust/render/figure.hpp>

namespace gaittrust::gui {

double effective_ui_scale(const UiSettings& ui, double monitor_scale) {
  const double s = ui.ui_scale > 0.0 ? ui.ui_scale : monitor_scale;
  return std::clamp(s, UiSettings::kMinScale, UiSettings::kMaxScale);
}

void apply_style(Theme theme, double scale) {
  ImGuiStyle style;  // fresh: ScaleAllSizes multiplies, so it must start from the unscaled sizes
  if (theme == Theme::light) {
    ImGui::StyleColorsLight(&style);
    // ImGui's light theme draws window edges faintly; the panels sit edge to edge.
    style.Colors[ImGuiCol_Border] = ImVec4(0.0f, 0.0f, 0.0f, 0.22f);
    style.Colors[ImGuiCol_WindowBg] = ImVec4(0.96f, 0.96f, 0.96f, 1.0f);
    style.FrameBorderSize = 1.0f;
  } else {
    ImGui::StyleColorsDark(&style);
  }
  style.WindowRounding = 3.0f;
  style.ScaleAllSizes(static_cast<float>(scale));
  ImGui::GetStyle() = style;
}

std::string apply_look(Theme theme, double scale) {
  apply_style(theme, scale);
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  const std::string font = render::load_ui_font(io, kBaseFontPx * static_cast<float>(scale));
  io.Fonts->Build();
  return font;
}

}  // namespace gaittrust::gui
