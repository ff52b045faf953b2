#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <gaittrust/model/parameter_registry.hpp>
#include <string>

#include "gui/item_tooltip.hpp"
#include "gui/panels/panels.hpp"
#include "gui/parameter_widgets.hpp"
#include "gui/row_layout.hpp"

namespace gaittrust::gui {

namespace {

// Worst (largest) deviation among the samples inside an interval.
double worst_inside(const DeviationCurve& c, const TrustInterval& iv) {
  double worst = 0.0;
  for (int i = 0; i < c.samples; ++i) {
    if (iv.contains(c.phase(i))) {
      worst = std::max(worst, c.deviation_deg[i]);
    }
  }
  return worst;
}

// Whether `def` is the rule's kind (drawn as radio buttons, not as a slider).
bool sets_the_kind(const ParameterDef& def) {
  TrustRule probe;
  def.set(probe, static_cast<double>(TrustRuleKind::smooth));
  return probe.kind == TrustRuleKind::smooth;
}

void rule_controls(PanelContext& c) {
  const TrustRule& rule = c.wb.doc.rule();
  int kind = static_cast<int>(rule.kind);
  ImGui::TextUnformatted("Rule");
  bool kind_changed = false;
  for (const TrustRuleKind k :
       {TrustRuleKind::threshold, TrustRuleKind::window, TrustRuleKind::smooth}) {
    const std::string name(rule_kind_name(k));
    if (k != TrustRuleKind::threshold) {
      same_line_if_fits(checkbox_width(name.c_str()));
    }
    kind_changed |= ImGui::RadioButton(name.c_str(), &kind, static_cast<int>(k));
    item_tooltip(k == TrustRuleKind::threshold ? "Trusted where the deviation is at most the "
                                                 "threshold (drag the red line on the plot)"
                 : k == TrustRuleKind::window
                     ? "Trusted in a window of the given phase width around each deviation minimum"
                     : "G falls linearly from 1 to 0 between two deviations");
  }
  if (kind_changed) {
    TrustRule next = rule;
    next.kind = static_cast<TrustRuleKind>(kind);
    c.actions.push(action::SetRule{next});
  }
  // The current kind's own values, then those of every kind, in the registry's order.
  for (const ParameterDef& def : rule_parameters()) {
    if (sets_the_kind(def) || (def.rule_kind && *def.rule_kind != rule.kind)) {
      continue;
    }
    if (def.negative_means_none) {
      // An optional limit: a switch, and its slider while it is on.
      bool on = def.get(rule) >= 0.0;
      if (ImGui::Checkbox("speed limit", &on)) {
        constexpr double kFirstLimitDegS = 360.0;  // where switching it on starts
        TrustRule next = rule;
        def.set(next, on ? kFirstLimitDegS : -1.0);
        c.actions.push(action::SetRule{next});
      }
      item_tooltip("Also untrusted where the head turns faster than a limit (deg/s)");
      if (!on) {
        continue;
      }
    }
    parameter_slider(c, def);
  }
}

void interval_table(PanelContext& c) {
  const TrustTable& table = c.wb.table;
  c.drawn.trust_revision = c.wb.computed_revision();
  c.drawn.trust_trusted_fraction = table.trusted_fraction();
  ImGui::Text("trusted: %.1f %% of the cycle", 100.0 * table.trusted_fraction());
  if (table.kind != TrustKind::step) {
    ImGui::TextDisabled("sampled table: %zu samples", table.samples.size());
    return;
  }
  if (!ImGui::BeginTable("intervals", 4,
                         ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY |
                             ImGuiTableFlags_SizingStretchProp,        // "worst (deg)" wider
                         ImVec2(0, 9.375f * ImGui::GetFontSize()))) {  // 150 px at 16 px
    return;
  }
  ImGui::TableSetupColumn("begin");
  ImGui::TableSetupColumn("end");
  ImGui::TableSetupColumn("width");
  ImGui::TableSetupColumn("worst (deg)");
  ImGui::TableHeadersRow();
  for (const auto& iv : table.intervals) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::Text("%.4f", iv.begin);
    ImGui::TableNextColumn();
    ImGui::Text("%.4f", iv.end);
    ImGui::TableNextColumn();
    ImGui::Text("%.4f", iv.width());
    ImGui::TableNextColumn();
    ImGui::Text("%.2f", worst_inside(c.wb.curve, iv));
  }
  ImGui::EndTable();
}

void export_controls(PanelContext& c) {
  FieldState& f = c.fields;
  ImGui::TextUnformatted("Export");
  int format = static_cast<int>(f.export_format);
  if (ImGui::Combo("format", &format, "JSON\0CSV\0YAML\0C++ header\0")) {
    f.export_format = static_cast<io::TrustFileFormat>(format);
    static const char* ext[] = {".json", ".csv", ".yaml", ".hpp"};
    const auto dot = f.export_path.find_last_of('.');
    f.export_path =
        (dot == std::string::npos ? f.export_path : f.export_path.substr(0, dot)) + ext[format];
  }
  item_tooltip(
      "The table's format: JSON, CSV, YAML (a ROS parameter file) or a self-contained C++ "
      "header; the path's extension follows it");
  ImGui::SetNextItemWidth(-4.375f * ImGui::GetFontSize());  // room for the button (70 px at 16)
  ImGui::InputText("##export", &f.export_path);
  item_tooltip("The file Export (and Ctrl+E) writes");
  ImGui::SameLine();
  if (ImGui::Button("Export")) {
    c.actions.push(action::ExportTrust{f.export_path, f.export_format});
  }
  note_item(c, "trust Export");
  item_tooltip(
      "Write the trust table as `gaittrust trust` writes it for this gait and rule "
      "(atomically; Ctrl+E)");
  if (!c.wb.last_export.empty()) {
    ImGui::TextWrapped("written: %s", c.wb.last_export.c_str());
  }
}

void overlay_controls(PanelContext& c) {
  ImGui::TextUnformatted("Overlay a trust table");
  ImGui::SetNextItemWidth(-4.375f * ImGui::GetFontSize());  // room for the button (70 px at 16)
  ImGui::InputTextWithHint("##overlay", "*.trust.json / .csv / .yaml", &c.fields.overlay_path);
  item_tooltip("A trust table file to draw over the plot (JSON, CSV or YAML)");
  ImGui::SameLine();
  if (ImGui::Button("Load")) {
    c.actions.push(action::LoadOverlay{c.fields.overlay_path});
  }
  item_tooltip(
      "Draw the table's trusted phases in purple on the plot, to compare it with the rule");
  if (c.wb.overlay) {
    ImGui::TextDisabled("overlay (purple): %s", c.wb.overlay_path.c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("clear")) {
      c.actions.push(action::ClearOverlay{});
    }
    item_tooltip("Remove the overlay from the plot");
  }
}

}  // namespace

void trust_panel(PanelContext& c) {
  rule_controls(c);
  interval_table(c);
  ImGui::Separator();
  export_controls(c);
  overlay_controls(c);
}

}  // namespace gaittrust::gui
