#include "gui/probe.hpp"

#include <imgui.h>
#include <imgui_internal.h>

#include <cstdio>
#include <gaittrust/parameter_registry.hpp>
#include <string_view>

#include "gui/item_tooltip.hpp"

namespace gaittrust::gui {

namespace {

std::string line_of(const std::string& s) {
  const auto nl = s.find('\n');
  return nl == std::string::npos ? s : s.substr(0, nl);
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
  // The panels drawn this frame, back to front (ImGui draws its windows in this order), by title
  // without "###id": tests check which panel is in front where panels overlap.
  std::string windows;
  if (const ImGuiContext* g = ImGui::GetCurrentContext()) {
    for (const ImGuiWindow* w : g->Windows) {
      if (w->Active && !(w->Flags & (ImGuiWindowFlags_ChildWindow | ImGuiWindowFlags_Tooltip |
                                     ImGuiWindowFlags_Popup))) {
        const std::string_view name = w->Name;
        if (!windows.empty()) {
          windows += '|';
        }
        windows += name.substr(0, name.find("##"));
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
        popups += (popups.empty() ? "" : "|") + std::string(name);
      }
    }
  }
  add("popups", popups);
  for (const auto& [name, r] : wb.drawn.items) {
    std::snprintf(buf, sizeof buf, "item %s %.0f %.0f %.0f %.0f\n", name.c_str(), r[0], r[1], r[2],
                  r[3]);
    out += buf;
  }
  return out;
}

}  // namespace gaittrust::gui
