#include <algorithm>
#include <cmath>
#include <gaittrust/render/figure.hpp>
#include <gaittrust/render/plot_widget.hpp>
#include <gaittrust/render/xy_figure.hpp>

#include "data_range.hpp"
#include "offscreen_figure.hpp"

namespace gaittrust::render {

ImU32 xy_series_colour(std::size_t index) {
  // Distinct on the dark background, and from each other for the common kinds of colour blindness
  // as far as 8 colours can be (Okabe-Ito, brightened where they were too dark).
  static const ImU32 palette[] = {IM_COL32(230, 159, 0, 255),   IM_COL32(86, 180, 233, 255),
                                  IM_COL32(0, 200, 140, 255),   IM_COL32(240, 228, 66, 255),
                                  IM_COL32(60, 140, 230, 255),  IM_COL32(230, 94, 0, 255),
                                  IM_COL32(224, 140, 190, 255), IM_COL32(200, 200, 200, 255)};
  return palette[index % (sizeof palette / sizeof palette[0])];
}

namespace {

// The x range of every panel (shared, so panels compare by position), with room for the dodge.
DataRange x_range(const XyFigureInput& in) {
  DataRange rx;
  for (const XyPanel& panel : in.panels) {
    for (const XySeries& s : panel.series) {
      for (const XyPoint& p : s.points) {
        rx.add(p.x);
      }
    }
  }
  if (!(rx.hi >= rx.lo)) {  // no points at all
    rx = {0, 1};
  }
  if (!(rx.hi > rx.lo)) {  // a single x: a range around it
    const double half = rx.lo != 0 ? 0.5 * std::fabs(rx.lo) : 0.5;
    rx = {rx.lo - half, rx.hi + half};
  }
  return rx;
}

void draw_panel(const XyFigureInput& in, const XyPanel& panel, DataRange rx, ImVec2 size) {
  DataRange ry;
  bool non_negative = true;
  for (const XySeries& s : panel.series) {
    for (const XyPoint& p : s.points) {
      ry.add(p.y - p.err);
      ry.add(p.y + p.err);
      non_negative = non_negative && p.y - p.err >= 0;
    }
  }
  if (!(ry.hi >= ry.lo)) {  // no points: an empty frame
    ry = {0, 1};
  }
  // Errors and distances are >= 0: then the axis starts at 0, so values compare by height.
  if (non_negative) {
    ry.add(0.0);
  }
  if (!(ry.hi > ry.lo)) {
    ry.hi = ry.lo + 1.0;
  }
  const double x_span = rx.hi - rx.lo, y_span = ry.hi - ry.lo;
  rx.lo -= 0.1 * x_span;
  rx.hi += 0.1 * x_span;
  ry.hi += 0.08 * y_span;
  if (!non_negative) {
    ry.lo -= 0.08 * y_span;
  }
  // The y label on the title line: the plot widget would put it over the top tick's label.
  ImGui::TextUnformatted(panel.title.c_str());
  if (!in.y_label.empty()) {
    ImGui::SameLine(0, ImGui::GetFontSize() * 2);
    ImGui::TextDisabled("y: %s", in.y_label.c_str());
  }
  Plot plot;
  if (!plot.begin(panel.title.c_str(), ImVec2(size.x, size.y - ImGui::GetFrameHeightWithSpacing()),
                  {rx.lo, rx.hi, in.x_label}, {ry.lo, ry.hi, ""})) {
    return;
  }
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const double n = static_cast<double>(panel.series.size());
  for (std::size_t i = 0; i < panel.series.size(); ++i) {
    const ImU32 colour = xy_series_colour(i);
    const double shift = (static_cast<double>(i) - (n - 1) / 2) * in.dodge * x_span;
    std::vector<XyPoint> pts = panel.series[i].points;
    std::stable_sort(pts.begin(), pts.end(),
                     [](const XyPoint& a, const XyPoint& b) { return a.x < b.x; });
    std::vector<ImVec2> line;
    for (const XyPoint& p : pts) {
      line.push_back(plot.to_screen(p.x + shift, p.y));
    }
    dl->AddPolyline(line.data(), static_cast<int>(line.size()), colour, ImDrawFlags_None, 2.0f);
    for (const XyPoint& p : pts) {
      const ImVec2 c = plot.to_screen(p.x + shift, p.y);
      if (p.err > 0) {
        const ImVec2 top = plot.to_screen(p.x + shift, p.y + p.err);
        const ImVec2 bottom = plot.to_screen(p.x + shift, p.y - p.err);
        dl->AddLine(top, bottom, colour, 2.0f);
        dl->AddLine(ImVec2(c.x - 6, top.y), ImVec2(c.x + 6, top.y), colour, 2.0f);
        dl->AddLine(ImVec2(c.x - 6, bottom.y), ImVec2(c.x + 6, bottom.y), colour, 2.0f);
      }
      dl->AddCircleFilled(c, 5.5f, colour);
    }
  }
  plot.end();
}

void draw_legend(const XyFigureInput& in) {
  std::vector<std::string> names;  // every series name, in the order of its index
  for (const XyPanel& panel : in.panels) {
    for (std::size_t i = 0; i < panel.series.size(); ++i) {
      if (names.size() <= i) {
        names.resize(i + 1);
      }
      if (names[i].empty()) {
        names[i] = panel.series[i].name;
      }
    }
  }
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float font = ImGui::GetFontSize();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) {
      ImGui::SameLine(0, font * 1.5f);
    }
    const ImVec2 p = ImGui::GetCursorScreenPos();
    dl->AddRectFilled(ImVec2(p.x, p.y + font * 0.2f), ImVec2(p.x + font * 0.8f, p.y + font),
                      xy_series_colour(i));
    ImGui::Dummy(ImVec2(font, font));
    ImGui::SameLine();
    ImGui::TextUnformatted(names[i].c_str());
  }
}

}  // namespace

RgbaImage render_xy_figure(const XyFigureInput& in) {
  OffscreenFigure figure(in.width, in.height, "xy figure");
  if (!in.title.empty()) {
    ImGui::TextUnformatted(in.title.c_str());
  }
  draw_legend(in);
  const int columns = std::max(1, std::min(in.columns, static_cast<int>(in.panels.size())));
  const int rows = (static_cast<int>(in.panels.size()) + columns - 1) / columns;
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const ImVec2 spacing = ImGui::GetStyle().ItemSpacing;
  const ImVec2 cell((avail.x - spacing.x * (columns - 1)) / columns,
                    (avail.y - spacing.y * (std::max(rows, 1) - 1)) / std::max(rows, 1));
  const DataRange rx = x_range(in);
  for (std::size_t p = 0; p < in.panels.size(); ++p) {
    if (p % columns != 0) {
      ImGui::SameLine();
    }
    ImGui::BeginGroup();
    draw_panel(in, in.panels[p], rx, cell);
    ImGui::EndGroup();
  }
  return figure.finish();
}

}  // namespace gaittrust::render
