#pragma once
// Rows of widgets that wrap instead of running off a panel's edge (a large UI scale, a narrow
// panel): the widths of common widgets at the current font and style, and SameLine() only where
// the next widget still fits.
#include <imgui.h>

namespace gaittrust::gui {

// An ImGui::Button's width for `label` (text before "##", frame padding either side).
float button_width(const char* label);
// A Checkbox's or RadioButton's width: its box, the inner spacing and the label.
float checkbox_width(const char* label);
// Text's width.
float text_width(const char* text);

// Call after an item, before the next one: SameLine() when an item `width` wide fits right of the
// last one inside the window's content region (returns true); else the next item starts a new
// line (false).
bool same_line_if_fits(float width);

}  // namespace gaittrust::gui
