// The Optimise panel: the keys and ranges to vary (from the registry), the objectives and
// constraints, population, generations and seed; Run (`gaittrust optimize`'s search from the
// current gait and rule, in the background) and Cancel; the progress; the front plotted as it
// grows, the starting gait and the current gait marked. Clicking a point of the front loads its
// gait as one undo step. The fields are the panel's (FieldState), not the document's.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gaittrust/model/parameter_registry.hpp>
#include <gaittrust/render/plot_widget.hpp>
#include <string>
#include <vector>

#include "gui/item_tooltip.hpp"
#include "gui/panels/panels.hpp"
#include "gui/row_layout.hpp"
#include "gui/ui_theme.hpp"

namespace gaittrust::gui {

namespace {

constexpr float kBoundEm = 4.0f;       // a range's LO or HI field
constexpr float kCountEm = 5.5f;       // population, generations, seed
constexpr float kPickRadiusEm = 0.6f;  // how near a click must be to a point of the front

// The keys a search can vary: the registry's real-valued gait keys.
std::vector<const ParameterDef*> optimize_keys() {
  std::vector<const ParameterDef*> keys;
  for (const ParameterDef& d : gait_parameters()) {
    if (!d.is_integer) {
      keys.push_back(&d);
    }
  }
  return keys;
}

// A new row: the first key not varied yet, over its slider range widened to hold the gait's value.
OptimizeVaryRow new_vary_row(const OptimizeSettings& s, const Gait& gait) {
  for (const ParameterDef* d : optimize_keys()) {
    const bool used = std::any_of(s.vary.begin(), s.vary.end(),
                                  [&](const OptimizeVaryRow& r) { return r.key == d->key; });
    if (!used) {
      const double v = d->get(gait);
      return {std::string(d->key), std::min(d->slider_min, v), std::max(d->slider_max, v)};
    }
  }
  return {};
}

void vary_rows(PanelContext& c) {
  OptimizeSettings& s = c.fields.optimize;
  const auto keys = optimize_keys();
  const float em = ImGui::GetFontSize();
  ImGui::TextUnformatted("Vary");
  item_tooltip(
      "Gait keys and the ranges to search (optimize --vary KEY=LO:HI); each range must "
      "hold the current gait's value (it is in the first population)");
  for (std::size_t i = 0; i < s.vary.size(); ++i) {
    OptimizeVaryRow& row = s.vary[i];
    ImGui::PushID(static_cast<int>(i));
    ImGui::SetNextItemWidth(std::max(4.0f * em, ImGui::GetContentRegionAvail().x -
                                                    2.0f * kBoundEm * em - button_width("x") -
                                                    3.0f * ImGui::GetStyle().ItemSpacing.x));
    if (ImGui::BeginCombo("##key", row.key.c_str())) {
      for (const ParameterDef* d : keys) {
        if (ImGui::Selectable(std::string(d->key).c_str(), row.key == d->key)) {
          row.key = std::string(d->key);
          const double v = d->get(c.wb.doc.gait());
          row.lo = std::min(d->slider_min, v);
          row.hi = std::max(d->slider_max, v);
        }
      }
      ImGui::EndCombo();
    }
    if (const ParameterDef* d = find_parameter(row.key)) {
      item_tooltip(std::string(d->description));
    }
    ImGui::SameLine();
    ImGui::SetNextItemWidth(kBoundEm * em);
    ImGui::InputDouble("##lo", &row.lo, 0.0, 0.0, "%.4g");
    item_tooltip("LO: the range's lower end");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(kBoundEm * em);
    ImGui::InputDouble("##hi", &row.hi, 0.0, 0.0, "%.4g");
    item_tooltip("HI: the range's upper end");
    ImGui::SameLine();
    const bool remove = ImGui::Button("x");
    item_tooltip("Vary this key no more");
    ImGui::PopID();
    if (remove) {
      s.vary.erase(s.vary.begin() + static_cast<long>(i));
      break;
    }
  }
  if (ImGui::Button("+ key")) {
    OptimizeVaryRow row = new_vary_row(s, c.wb.doc.gait());
    if (!row.key.empty()) {
      s.vary.push_back(row);
    }
  }
  item_tooltip("Vary one more gait key");
}

void objective_boxes(PanelContext& c) {
  OptimizeSettings& s = c.fields.optimize;
  ImGui::TextUnformatted("Objectives");
  for (const optimize::ObjectiveDef& d : optimize::objective_defs()) {
    const std::string name(d.name);
    const auto at = std::find(s.objectives.begin(), s.objectives.end(), d.id);
    bool on = at != s.objectives.end();
    same_line_if_fits(checkbox_width(name.c_str()));
    if (ImGui::Checkbox(name.c_str(), &on)) {
      if (on) {
        s.objectives.push_back(d.id);
        // In the registry's order, as the command line lists them for this choice.
        std::sort(s.objectives.begin(), s.objectives.end());
      } else {
        s.objectives.erase(at);
      }
    }
    item_tooltip(std::string(d.description) + (d.maximise ? " (maximised)" : " (minimised)"));
  }
}

void constraint_rows(PanelContext& c) {
  OptimizeSettings& s = c.fields.optimize;
  ImGui::TextUnformatted("Constraints");
  item_tooltip(
      "NAME>=V or NAME<=V on an objective (optimize --constraint), e.g. "
      "trusted-share>=0.02 or blur<=60");
  for (std::size_t i = 0; i < s.constraints.size(); ++i) {
    ImGui::PushID(static_cast<int>(100 + i));
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - button_width("x") -
                            ImGui::GetStyle().ItemSpacing.x);
    ImGui::InputText("##constraint", &s.constraints[i]);
    ImGui::SameLine();
    const bool remove = ImGui::Button("x");
    ImGui::PopID();
    if (remove) {
      s.constraints.erase(s.constraints.begin() + static_cast<long>(i));
      break;
    }
  }
  if (ImGui::Button("+ constraint")) {
    s.constraints.push_back("trusted-share>=0.02");
  }
}

void search_counts(PanelContext& c) {
  OptimizeSettings& s = c.fields.optimize;
  const float w = kCountEm * ImGui::GetFontSize();
  ImGui::SetNextItemWidth(w);
  ImGui::InputInt("population", &s.population, 4, 40);
  item_tooltip("Gaits per generation: a multiple of 4 from 8 (NSGA-II's rule)");
  ImGui::SetNextItemWidth(w);
  ImGui::InputInt("generations", &s.generations, 1, 10);
  item_tooltip("Generations after the first: population x (generations + 1) evaluations");
  int seed = static_cast<int>(std::clamp<long long>(s.seed, 0, 2147483647));
  ImGui::SetNextItemWidth(w);
  if (ImGui::InputInt("seed", &seed, 1, 10)) {
    s.seed = std::max(0, seed);
  }
  item_tooltip("The same seed, the same front (as gaittrust optimize --seed)");
}

void run_controls(PanelContext& c) {
  const OptimizeModel& m = c.wb.optimizer;
  if (m.running()) {
    if (ImGui::Button("Cancel##optimize")) {
      c.actions.push(action::CancelOptimize{});
    }
    note_item(c, "optimize Cancel");
    item_tooltip("Stop the search (the front found so far stays)");
  } else {
    if (ImGui::Button("Run##optimize")) {
      c.actions.push(action::StartOptimize{c.fields.optimize});
    }
    note_item(c, "optimize Run");
    item_tooltip(
        "Search from the current gait and trust rule, in the background "
        "(gaittrust optimize's search: NSGA-II on pagmo2)");
  }
  if (!m.has_run()) {
    return;
  }
  const OptimizeSnapshot& snap = m.snapshot();
  const int total = m.spec().generations + 1;
  const float done = static_cast<float>(snap.generation + 1) / static_cast<float>(total);
  char text[128];
  std::snprintf(text, sizeof text, "generation %d/%d, %zu evaluations, %.1f s", snap.generation + 1,
                total, snap.evaluations, m.elapsed_s());
  ImGui::SameLine();
  ImGui::ProgressBar(done, ImVec2(-1.0f, 0.0f), text);
  const char* state = m.state() == OptimizeModel::State::running     ? "searching"
                      : m.state() == OptimizeModel::State::cancelled ? "cancelled"
                      : m.state() == OptimizeModel::State::failed    ? "failed"
                                                                     : "done";
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
  ImGui::TextWrapped("%s: %zu gaits on the front%s", state, snap.front.size(),
                     snap.front.empty() ? "" : " (click one to load it)");
  ImGui::PopStyleColor();
}

// What the plot's axes show: the first two objectives, or with one the first key against it.
struct FrontAxes {
  std::string x_label, y_label;
  bool key_on_x = false;
  double x(const optimize::SearchSpec& s, const optimize::Evaluation& e) const {
    return key_on_x ? e.values[0] : e.score.value(s.objectives[0]);
  }
  double y(const optimize::SearchSpec& s, const optimize::Evaluation& e) const {
    return e.score.value(s.objectives[key_on_x ? 0 : 1]);
  }
};

FrontAxes front_axes(const optimize::SearchSpec& s) {
  FrontAxes a;
  a.key_on_x = s.objectives.size() < 2;
  a.x_label =
      a.key_on_x ? s.vary[0].key : std::string(optimize::objective_def(s.objectives[0]).column);
  a.y_label = std::string(optimize::objective_def(s.objectives[a.key_on_x ? 0 : 1]).column);
  return a;
}

// [lo, hi] around the values, padded by a tenth (and widened when they are all one value).
render::PlotAxis padded_axis(const std::vector<double>& v, std::string label) {
  double lo = *std::min_element(v.begin(), v.end()), hi = *std::max_element(v.begin(), v.end());
  const double pad = hi > lo ? 0.1 * (hi - lo) : std::max(1e-3, 0.1 * std::fabs(hi));
  return render::PlotAxis{lo - pad, hi + pad, std::move(label)};
}

void front_plot(PanelContext& c, ImVec2 size) {
  const OptimizeModel& m = c.wb.optimizer;
  const OptimizeSnapshot& snap = m.snapshot();
  if (!m.has_run() || !snap.start) {
    return;
  }
  const optimize::SearchSpec& spec = m.spec();
  const FrontAxes axes = front_axes(spec);
  // The current gait's scores under the run's rule; the key value of a one-objective plot.
  std::optional<optimize::Evaluation> current;
  if (const auto& score = m.current_score()) {
    optimize::Evaluation e;
    e.score = *score;
    e.values.push_back(gait_parameter(spec.vary[0].key, "optimize").get(c.wb.doc.gait()));
    current = e;
  }
  std::vector<double> xs, ys;
  std::vector<const optimize::Evaluation*> marks{&*snap.start};
  if (current) {
    marks.push_back(&*current);
  }
  for (const optimize::Evaluation* e : marks) {
    xs.push_back(axes.x(spec, *e));
    ys.push_back(axes.y(spec, *e));
  }
  for (const auto& e : snap.front) {
    xs.push_back(axes.x(spec, e));
    ys.push_back(axes.y(spec, e));
  }
  const ThemeColors& tc = theme_colors(c.wb.ui.theme);
  render::Plot plot;
  plot.legend_entry("front", tc.plot_main, render::LegendMark::dot);
  plot.legend_entry("start", tc.plot_second, render::LegendMark::dot);
  plot.legend_entry("current gait", tc.plot_cursor, render::LegendMark::dot);
  if (!plot.begin("##front", size, padded_axis(xs, axes.x_label), padded_axis(ys, axes.y_label))) {
    return;
  }
  plot.point(axes.x(spec, *snap.start), axes.y(spec, *snap.start), tc.plot_second);
  for (std::size_t i = 0; i < snap.front.size(); ++i) {
    const auto& e = snap.front[i];
    plot.point(axes.x(spec, e), axes.y(spec, e), tc.plot_main);
    const ImVec2 p = plot.to_screen(axes.x(spec, e), axes.y(spec, e));
    c.drawn.items["optimize point " + std::to_string(i)] = {p.x - 4, p.y - 4, p.x + 4, p.y + 4};
  }
  if (current) {
    const ImVec2 p = plot.to_screen(axes.x(spec, *current), axes.y(spec, *current));
    ImGui::GetWindowDrawList()->AddCircle(p, 7.0f, tc.plot_cursor, 0, 2.0f);
    c.drawn.items["optimize current"] = {p.x - 7, p.y - 7, p.x + 7, p.y + 7};
  }
  // The area takes the click (no window drag); the nearest point within reach is loaded.
  const render::PlotRect area = plot.area();
  ImGui::SetCursorScreenPos(area.min);
  ImGui::InvisibleButton("##front_area", ImVec2(area.max.x - area.min.x, area.max.y - area.min.y));
  note_item(c, "optimize plot");
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  const float reach = kPickRadiusEm * ImGui::GetFontSize();
  int nearest = -1;
  float best = reach * reach;
  for (std::size_t i = 0; i < snap.front.size(); ++i) {
    const ImVec2 p = plot.to_screen(axes.x(spec, snap.front[i]), axes.y(spec, snap.front[i]));
    const float d = (p.x - mouse.x) * (p.x - mouse.x) + (p.y - mouse.y) * (p.y - mouse.y);
    if (d <= best) {
      best = d;
      nearest = static_cast<int>(i);
    }
  }
  if (nearest >= 0 && ImGui::IsItemHovered()) {
    const auto& e = snap.front[static_cast<std::size_t>(nearest)];
    std::vector<std::string> lines;
    char line[160];
    for (std::size_t k = 0; k < spec.vary.size(); ++k) {
      std::snprintf(line, sizeof line, "%s %.4f", spec.vary[k].key.c_str(), e.values[k]);
      lines.emplace_back(line);
    }
    for (optimize::Objective id : spec.objectives) {
      std::snprintf(line, sizeof line, "%s %.4g",
                    std::string(optimize::objective_def(id).column).c_str(), e.score.value(id));
      lines.emplace_back(line);
    }
    lines.emplace_back("click: load this gait (Ctrl+Z undoes)");
    plot.tooltip(lines);
  }
  if (nearest >= 0 && ImGui::IsItemClicked(ImGuiMouseButton_Left)) {
    c.actions.push(action::UseFrontGait{
        m.gait_of(snap.front[static_cast<std::size_t>(nearest)]),
        "front gait " + std::to_string(nearest + 1) + " of " + std::to_string(snap.front.size())});
  }
  plot.end();
}

}  // namespace

void optimize_panel(PanelContext& c) {
  vary_rows(c);
  objective_boxes(c);
  constraint_rows(c);
  search_counts(c);
  ImGui::Separator();
  run_controls(c);
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  front_plot(c, ImVec2(avail.x, std::max(160.0f, avail.y)));
}

}  // namespace gaittrust::gui
