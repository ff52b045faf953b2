#pragma once
// The workbench's look: the dark or light theme and the UI scale (HiDPI monitors, View > UI scale),
// applied to the current ImGui context as a fresh style scaled as a whole and a font atlas built
// at 16 px times the scale (crisp text, not a stretched texture). No OpenGL here: the caller
// uploads the rebuilt atlas (main_gui.cpp, between frames).
#include <imgui.h>

#include <string>

#include "gui/ui_settings.hpp"

namespace gaittrust::gui {

inline constexpr float kBaseFontPx = 16.0f;

// Rebuilds style and fonts; returns the font file used ("" for ImGui's built-in font).
std::string apply_look(Theme theme, double scale);

// The style alone (no font rebuild), for contexts whose fonts are fixed (tests).
void apply_style(Theme theme, double scale);

// The colours panels draw themselves (plots, marks, messages), per theme: the dark theme's are
// bright on a dark plot, the light theme's dark enough to read on a light one. Text colours keep
// a contrast ratio of at least 4.5 against the plot and the window (WCAG 2's for text), line
// colours at least 3 (for graphics); tests/gui/test_theme_tooltips.cpp checks both themes.
struct ThemeColors {
  ImU32 plot_label;     // labelled marks on a plot: the deviation minima, in yellow on dark
  ImU32 plot_limit;     // a limit line and its label: threshold, speed or blur limit
  ImU32 plot_cursor;    // the phase cursor
  ImU32 plot_main;      // the curve a plot is about (deviation, timed phase and speed)
  ImU32 plot_second;    // the curve beside it (angular speed, the uniform gait)
  ImU32 plot_trusted;   // trusted phases, as bands
  ImVec4 warning_text;  // a message in place of a result ("no timing meets the limit")
};
const ThemeColors& theme_colors(Theme theme);

// WCAG 2 contrast ratio of two opaque colours, 1 (same) to 21 (black on white).
double contrast_ratio(const ImVec4& a, const ImVec4& b);

}  // namespace gaittrust::gui
