#include "gui/panel_cover.hpp"

#include <imgui_internal.h>

#include <algorithm>

namespace gaittrust::gui {

namespace {

// Rectangles that share more than a sliver (panels tiled edge to edge do not overlap).
bool overlap(const ImRect& a, const ImRect& b) {
  const float e = 0.5f;
  return a.Min.x < b.Max.x - e && b.Min.x < a.Max.x - e && a.Min.y < b.Max.y - e &&
         b.Min.y < a.Max.y - e;
}

bool contains(const ImRect& outer, const ImRect& inner) {
  return outer.Min.x <= inner.Min.x && outer.Min.y <= inner.Min.y && outer.Max.x >= inner.Max.x &&
         outer.Max.y >= inner.Max.y;
}

}  // namespace

void PanelCover::plan(const std::vector<std::string>& titles) {
  entries_.clear();
  const ImGuiContext& g = *ImGui::GetCurrentContext();
  // The windows of the last frame, back to front; child windows draw inside their parents. A
  // panel skipped last frame still counts where it was (else it would show every other frame).
  std::vector<const ImGuiWindow*> shown;
  for (const ImGuiWindow* w : g.Windows) {
    const bool skipped = std::find(skipped_.begin(), skipped_.end(), w->ID) != skipped_.end();
    if ((skipped || (w->WasActive && !w->Hidden)) && !(w->Flags & ImGuiWindowFlags_ChildWindow)) {
      shown.push_back(w);
    }
  }
  const std::vector<ImGuiID> skipped_last = std::move(skipped_);
  skipped_.clear();
  auto index_of = [&](const std::string& title) -> long {
    const ImGuiWindow* w = ImGui::FindWindowByName(title.c_str());
    const auto it = std::find(shown.begin(), shown.end(), w);
    return it == shown.end() ? -1 : it - shown.begin();
  };
  std::vector<bool> hidden(shown.size(), false);
  for (const std::string& t : titles) {
    Entry e{t};
    const long i = index_of(t);
    if (i >= 0) {
      e.skipped_last_frame =
          std::find(skipped_last.begin(), skipped_last.end(), shown[i]->ID) != skipped_last.end();
      for (std::size_t k = static_cast<std::size_t>(i) + 1; k < shown.size(); ++k) {
        // In front and opaque where it covers (popups and tooltips come and go: not those).
        const bool panel = !(shown[k]->Flags & (ImGuiWindowFlags_Popup | ImGuiWindowFlags_Tooltip));
        if (panel && contains(shown[k]->Rect(), shown[i]->Rect())) {
          e.hidden = true;
          hidden[i] = true;
          skipped_.push_back(shown[i]->ID);
          break;
        }
      }
    }
    entries_.push_back(e);
  }
  for (Entry& e : entries_) {
    const long i = index_of(e.title);
    if (i < 0) {
      continue;  // first frame, or not shown last frame: keep the background
    }
    e.needs_background = false;
    for (long k = 0; k < i; ++k) {
      if (!hidden[k] && overlap(shown[k]->Rect(), shown[i]->Rect())) {
        e.needs_background = true;
      }
    }
  }
}

const PanelCover::Entry* PanelCover::find(const std::string& title) const {
  for (const Entry& e : entries_) {
    if (e.title == title) {
      return &e;
    }
  }
  return nullptr;
}

bool PanelCover::hidden(const std::string& title) const {
  const Entry* e = find(title);
  return e && e->hidden;
}

ImGuiWindowFlags PanelCover::background_flags(const std::string& title) const {
  const Entry* e = find(title);
  return e && !e->needs_background ? ImGuiWindowFlags_NoBackground : 0;
}

ImGuiWindowFlags PanelCover::return_flags(const std::string& title) const {
  const Entry* e = find(title);
  return e && e->skipped_last_frame ? ImGuiWindowFlags_NoFocusOnAppearing : 0;
}

}  // namespace gaittrust::gui
