#include "gui/item_tooltip.hpp"

#include <imgui.h>

#include <cstddef>

namespace gaittrust::gui {

namespace {

// One frame's record; ImGui's frame count tells a stale one from the current one.
// The first `used` items are this frame's; the rest keep their strings' memory for the next
// frames (assigned over, not freed and allocated again every frame).
struct Record {
  int frame = -1;
  std::vector<TooltipItem> items;
  std::size_t used = 0;
  std::string shown;
};

Record& record() {
  static Record r;
  if (r.frame != ImGui::GetFrameCount()) {
    r.frame = ImGui::GetFrameCount();
    r.used = 0;
    r.shown.clear();
  }
  return r;
}

}  // namespace

void item_tooltip(const char* text) {
  Record& r = record();
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  if (r.used == r.items.size()) {
    r.items.emplace_back();
  }
  TooltipItem& item = r.items[r.used++];
  item.rect = {a.x, a.y, b.x, b.y};
  item.text = text;
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    ImGui::SetTooltip("%s", text);
    r.shown = text;
  }
}

void item_tooltip(const std::string& text) {
  item_tooltip(text.c_str());
}

std::vector<TooltipItem> tooltip_items() {
  const Record& r = record();
  return {r.items.begin(), r.items.begin() + static_cast<std::ptrdiff_t>(r.used)};
}

std::string shown_tooltip() {
  return record().shown;
}

}  // namespace gaittrust::gui
