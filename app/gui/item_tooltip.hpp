#pragma once
// A tooltip on the widget just drawn, the one way every panel and menu adds one. ImGui 1.86
// (Debian 12) has no SetItemTooltip (1.89): this is it, shown also over a disabled widget (its
// tooltip then says why it is off). The items that carry a tooltip are recorded per frame with
// their place and text, so tests can hover them and the probe can say which one shows.
#include <array>
#include <string>
#include <vector>

namespace gaittrust::gui {

void item_tooltip(const char* text);
void item_tooltip(const std::string& text);

struct TooltipItem {
  std::array<float, 4> rect;  // min x, min y, max x, max y in pixels
  std::string text;
};

// The items given a tooltip in the current ImGui frame (empty before the first call of a frame).
std::vector<TooltipItem> tooltip_items();
// The tooltip shown in the current frame, "" when none.
std::string shown_tooltip();

}  // namespace gaittrust::gui
