#include "gui/probe.hpp"

#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cstdio>
#include <gaittrust/model/parameter_registry.hpp>
#include <string_view>

#include "gui/item_tooltip.hpp"

namespace gaittrust::gui {

namespace {

std::string line_of(const std::string& s) {
  const auto nl = s.find('\n');
  return nl == std::string::npos ? s : s.substr(0, nl);
}

// A window's title as shown (without "##id" or "###id").
std::string_view shown_name(const ImGuiWindow& w) {
  const std::string_view name = w.Name;
  return name.substr(0, name.find("##"));
}

bool is_panel(const ImGuiWindow& w) {
  return w.Active && !(w.Flags & (ImGuiWindowFlags_ChildWindow | ImGuiWindowFlags_Tooltip |
                                  ImGuiWindowFlags_Popup));
}

// Everything drawn this frame that does not fit where it is drawn, one "clipped WINDOW: what"
// line each: a window outside the display (or a child outside its parent), widgets reaching past
// a window's right edge (their text is cut there) or below a window that cannot scroll, a title
// longer than its title bar, and table cells (headers included) wider than their column. From
// ImGui's own records of the frame (item extents, table columns), so every widget counts, not
// only the named ones.
void audit_layout(const ImGuiContext& g, std::string& out) {
  constexpr float kSlack = 1.0f;  // rounding
  char buf[512];
  auto clipped = [&](const ImGuiWindow& w, const char* what, float got, float room) {
    std::snprintf(buf, sizeof buf, "clipped %s: %s (%.0f px past %.0f)\n", w.Name, what, got - room,
                  room);
    out += buf;
  };
  const ImVec2 display = g.IO.DisplaySize;
  for (const ImGuiWindow* w : g.Windows) {
    if (!w->Active || w->Hidden || (w->Flags & ImGuiWindowFlags_Tooltip)) {
      continue;
    }
    const ImRect r = w->Rect();
    // The window inside the display (a child: inside its parent's visible area).
    const bool child = (w->Flags & ImGuiWindowFlags_ChildWindow) && w->ParentWindow;
    const ImRect room = child ? w->ParentWindow->InnerClipRect : ImRect(0, 0, display.x, display.y);
    if (r.Max.x > room.Max.x + kSlack) {
      clipped(*w, child ? "right edge past its parent" : "right edge past the display", r.Max.x,
              room.Max.x);
    }
    if (r.Max.y > room.Max.y + kSlack && !(child && w->ParentWindow->ScrollbarY)) {
      clipped(*w, child ? "bottom past its parent" : "bottom past the display", r.Max.y,
              room.Max.y);
    }
    if (r.Min.x < room.Min.x - kSlack || r.Min.y < room.Min.y - kSlack) {
      clipped(*w, "left or top edge outside", std::min(r.Min.x, r.Min.y), 0.0f);
    }
    // Widgets: ImGui's extent of what was submitted (each item's right edge, label included).
    if (!w->ScrollbarX && w->DC.CursorMaxPos.x > w->WorkRect.Max.x + kSlack) {
      clipped(*w, "widgets past the right edge", w->DC.CursorMaxPos.x, w->WorkRect.Max.x);
    }
    // (A window with nothing but its menu bar, the main menu bar, has no such extent.)
    const bool has_widgets = w->DC.CursorMaxPos.y > w->DC.CursorStartPos.y;
    if ((w->Flags & ImGuiWindowFlags_NoScrollbar) && !(w->Flags & ImGuiWindowFlags_Popup) &&
        has_widgets && w->DC.CursorMaxPos.y > w->InnerClipRect.Max.y + kSlack) {
      clipped(*w, "widgets below the bottom edge", w->DC.CursorMaxPos.y, w->InnerClipRect.Max.y);
    }
    if (!(w->Flags & ImGuiWindowFlags_NoTitleBar) && !w->Collapsed) {
      // As ImGui lays the title out: frame padding either side, the close button's room.
      const ImGuiStyle& st = g.Style;
      float pad = 2.0f * st.FramePadding.x;
      if (w->HasCloseButton) {
        pad += g.FontSize + st.ItemInnerSpacing.x;
      }
      if (!(w->Flags & ImGuiWindowFlags_NoCollapse) &&
          st.WindowMenuButtonPosition != ImGuiDir_None) {
        pad += g.FontSize + st.ItemInnerSpacing.x;
      }
      const std::string name(shown_name(*w));
      const float text_w = ImGui::CalcTextSize(name.c_str()).x;
      if (text_w > w->SizeFull.x - pad + kSlack) {
        clipped(*w, "title longer than its title bar", text_w + pad, w->SizeFull.x);
      }
    }
  }
  // Tab labels: a tab narrower than its label is drawn with the label cut ("Deviati...").
  for (int i = 0; i < g.TabBars.GetMapSize(); ++i) {
    ImGuiTabBar* bar = const_cast<ImGuiContext&>(g).TabBars.TryGetMapData(i);
    if (!bar || bar->CurrFrameVisible != g.FrameCount) {
      continue;
    }
    for (int t = 0; t < bar->Tabs.Size; ++t) {
      const ImGuiTabItem& tab = bar->Tabs[t];
      if (tab.LastFrameVisible == g.FrameCount && tab.Width + kSlack < tab.ContentWidth) {
        std::snprintf(buf, sizeof buf,
                      "clipped tab bar at %.0f %.0f: tab %d's label cut (%.0f px of %.0f)\n",
                      bar->BarRect.Min.x, bar->BarRect.Min.y, t, tab.Width, tab.ContentWidth);
        out += buf;
      }
    }
  }
  // Table cells: each column's widest content (headers at their full label) against the column.
  for (int i = 0; i < g.Tables.GetMapSize(); ++i) {
    ImGuiTable* t = const_cast<ImGuiContext&>(g).Tables.TryGetMapData(i);
    if (!t || t->LastFrameActive != g.FrameCount || !t->OuterWindow ||
        (t->Flags & ImGuiTableFlags_ScrollX)) {
      continue;
    }
    for (int c = 0; c < t->ColumnsCount; ++c) {
      const ImGuiTableColumn& col = t->Columns[c];
      if (!col.IsEnabled || !col.IsVisibleX) {
        continue;
      }
      const float content =
          std::max({col.ContentMaxXFrozen, col.ContentMaxXUnfrozen, col.ContentMaxXHeadersIdeal});
      if (content > col.WorkMaxX + kSlack) {
        char what[32];
        std::snprintf(what, sizeof what, "column %d of a table", c);
        clipped(*t->OuterWindow, what, content, col.WorkMaxX);
      }
    }
  }
}

}  // namespace

std::string probe_text(const Workbench& wb) {
  std::string out;
  char buf[512];
  auto add = [&](const char* key, const std::string& value) {
    out += key;
    out += ' ';
    out += value;
    out += '\n';
  };
  auto num = [&](const char* key, double v) {
    std::snprintf(buf, sizeof buf, "%.9g", v);
    add(key, buf);
  };
  num("revision", static_cast<double>(wb.doc.revision()));
  num("plot_revision", static_cast<double>(wb.drawn.plot_revision));
  num("plot_max_deviation_deg", wb.drawn.plot_max_deviation_deg);
  for (const ParameterDef& def : gait_parameters()) {
    const std::string key = "value " + std::string(def.key);
    num(key.c_str(), def.get(wb.doc.gait()));
  }
  add("gait", wb.doc.gait().name);
  num("dirty", wb.doc.dirty());
  num("can_undo", wb.doc.can_undo());
  num("undo_steps", static_cast<double>(wb.doc.undo_steps()));
  add("path", wb.doc.path());
  num("phase", wb.view.phase);
  std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g %.9g", wb.view.plot.x_lo, wb.view.plot.x_hi,
                wb.view.plot.y_lo, wb.view.plot.y_hi);
  add("plot_view", buf);
  num("plot_hidden", wb.view.plot_hidden);  // the legend's hidden series (render::series_bit)
  num("playing", wb.view.playing);
  add("overlay", wb.overlay ? wb.overlay_path : "");
  add("recorded_curve", wb.recorded_curve ? wb.recorded_curve_path : "");
  num("plot_recorded_bins", wb.drawn.plot_recorded_bins);
  num("plot_speed_spikes", wb.drawn.plot_speed_spikes);
  num("replay_open", wb.replay.open);
  num("replay_loaded", wb.replay.loaded());
  add("replay_input", wb.replay.files.input);
  const render::OrbitCamera& cam = wb.replay.camera;
  std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g", cam.zoom, cam.pan_x, cam.pan_y);
  add("replay_camera", buf);  // zoom, pan x and y (px)
  const render::SceneBounds& framed = wb.replay.last_framed;
  std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g %.9g", framed.centre.x(), framed.centre.y(),
                framed.centre.z(), framed.extent_m);
  add("replay_framed", buf);  // centre x y z (m), extent (m)
  add("theme", wb.ui.theme == Theme::light ? "light" : "dark");
  num("ui_scale", wb.ui.ui_scale);
  num("layout_scale", wb.layout_scale);
  num("dialog", wb.dialog.asking());
  num("asking_unsaved", wb.asking_about_unsaved_changes());
  add("pending", wb.pending() == Workbench::Pending::recovered_edit ? "recovered_edit"
                 : wb.pending() == Workbench::Pending::quit         ? "quit"
                 : wb.pending() == Workbench::Pending::open         ? "open"
                 : wb.pending() == Workbench::Pending::new_document ? "new_document"
                                                                    : "none");
  add("recent", [&] {
    std::string r;
    for (const auto& f : wb.doc.recent_files()) r += (r.empty() ? "" : "|") + f;
    return r;
  }());
  num("show_shortcuts", wb.show_shortcuts);
  add("message", line_of(wb.message));
  add("status", line_of(wb.status));
  add("tooltip", line_of(shown_tooltip()));  // the first line of the tooltip shown, "" for none
  // An item held by the mouse (a slider being dragged): a test sends a key only after the drag's
  // release has been seen, else the shortcut lands while the slider is still active.
  const ImGuiContext* ctx = ImGui::GetCurrentContext();
  num("item_active", ctx && ctx->ActiveId != 0);
  // The panels drawn this frame, back to front (ImGui draws its windows in this order), by title
  // without "###id": tests check which panel is in front where panels overlap.
  std::string windows;
  if (const ImGuiContext* g = ImGui::GetCurrentContext()) {
    for (const ImGuiWindow* w : g->Windows) {
      if (is_panel(*w)) {
        if (!windows.empty()) {
          windows += '|';
        }
        windows += shown_name(*w);
      }
    }
  }
  add("windows", windows);
  // Popups, menus and modals on screen (drawn and not hidden: a modal that sizes itself is
  // hidden in its first frame), by title.
  std::string popups;
  if (const ImGuiContext* g = ImGui::GetCurrentContext()) {
    for (const ImGuiWindow* w : g->Windows) {
      if (w->Active && !w->Hidden && (w->Flags & ImGuiWindowFlags_Popup) &&
          !(w->Flags & ImGuiWindowFlags_Tooltip)) {
        std::string_view name = w->Name;  // "Title###id", or "##Menu_00" for a menu
        name = name.rfind("##", 0) == 0 ? name.substr(2) : name.substr(0, name.find("##"));
        // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "|" + std::string.
        if (!popups.empty()) {
          popups += '|';
        }
        popups += name;
      }
    }
  }
  add("popups", popups);
  if (const ImGuiContext* g = ImGui::GetCurrentContext()) {
    // Where each panel is ("panel TITLE x0 y0 x1 y1"), and what does not fit (audit_layout).
    for (const ImGuiWindow* w : g->Windows) {
      if (is_panel(*w)) {
        std::snprintf(buf, sizeof buf, "panel %s %.0f %.0f %.0f %.0f\n",
                      std::string(shown_name(*w)).c_str(), w->Pos.x, w->Pos.y, w->Pos.x + w->Size.x,
                      w->Pos.y + w->Size.y);
        out += buf;
      }
    }
    audit_layout(*g, out);
  }
  for (const auto& [name, r] : wb.drawn.items) {
    std::snprintf(buf, sizeof buf, "item %s %.0f %.0f %.0f %.0f\n", name.c_str(), r[0], r[1], r[2],
                  r[3]);
    out += buf;
  }
  return out;
}

}  // namespace gaittrust::gui
