#pragma once
// The workbench's look: the dark or light theme and the UI scale (HiDPI monitors, View > UI scale),
// applied to the current ImGui context as a fresh style scaled as a whole and a font atlas built
// at 16 px times the scale (crisp text, not a stretched texture). No OpenGL here: the caller
// uploads the rebuilt atlas (main_gui.cpp, between frames).
#include <string>

#include "gui/ui_settings.hpp"

namespace gaittrust::gui {

inline constexpr float kBaseFontPx = 16.0f;

// Rebuilds style and fonts; returns the font file used ("" for ImGui's built-in font).
std::string apply_look(Theme theme, double scale);

// The style alone (no font rebuild), for contexts whose fonts are fixed (tests).
void apply_style(Theme theme, double scale);

}  // namespace gaittrust::gui
