#include "gui/ui_theme.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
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

const ThemeColors& theme_colors(Theme theme) {
  // Dark: the colours the panels have always drawn. Light: the same hues, darkened until they
  // read on ImGui's white frames (the yellow becomes amber, the white cursor near-black).
  static const ThemeColors dark{IM_COL32(255, 210, 80, 255),     IM_COL32(240, 90, 90, 255),
                                IM_COL32(250, 250, 250, 200),    IM_COL32(90, 170, 255, 255),
                                IM_COL32(150, 150, 160, 200),    IM_COL32(80, 200, 120, 70),
                                ImVec4(1.0f, 0.55f, 0.45f, 1.0f)};
  static const ThemeColors light{IM_COL32(150, 95, 0, 255),        IM_COL32(200, 35, 35, 255),
                                 IM_COL32(30, 30, 30, 220),        IM_COL32(20, 100, 200, 255),
                                 IM_COL32(105, 105, 115, 220),     IM_COL32(60, 170, 90, 70),
                                 ImVec4(0.70f, 0.15f, 0.05f, 1.0f)};
  return theme == Theme::light ? light : dark;
}

double contrast_ratio(const ImVec4& a, const ImVec4& b) {
  auto luminance = [](const ImVec4& c) {
    auto lin = [](double v) {
      return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
    };
    return 0.2126 * lin(c.x) + 0.7152 * lin(c.y) + 0.0722 * lin(c.z);
  };
  const double la = luminance(a), lb = luminance(b);
  return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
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
