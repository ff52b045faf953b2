#include <algorithm>
#include <cmath>
#include <gaittrust/render/locomotion_figure.hpp>
#include <gaittrust/render/plot_widget.hpp>
#include <gaittrust/render/xy_figure.hpp>

#include "data_range.hpp"
#include "offscreen_figure.hpp"

namespace gaittrust::render {

ImU32 locomotion_body_colour(std::size_t index) {
  return xy_series_colour(index);
}

namespace {

constexpr ImU32 kPathColour = IM_COL32(150, 150, 160, 255);
constexpr ImU32 kLastCycleColour = IM_COL32(245, 245, 250, 255);

struct FloorRange {
  DataRange x, y;
};

FloorRange data_range(const LocomotionFigureInput& in) {
  FloorRange r;
  for (const auto& p : in.path) {
    r.x.add(p[0]);
    r.y.add(p[1]);
  }
  for (const LocomotionFigureBody& b : in.bodies) {
    for (const auto& p : b.points) {
      r.x.add(p[0] - in.body_radius_m);
      r.x.add(p[0] + in.body_radius_m);
      r.y.add(p[1] - in.body_radius_m);
      r.y.add(p[1] + in.body_radius_m);
    }
  }
  if (!(r.x.hi >= r.x.lo)) {  // nothing to draw
    r.x = {-0.5, 0.5};
    r.y = {-0.5, 0.5};
  }
  r.x.pad(0.05);
  r.y.pad(0.05);
  return r;
}

// Widens one axis so that a metre is as long on x as on y in a plot area of `area` pixels.
FloorRange equal_scale(FloorRange r, ImVec2 area) {
  const double w = r.x.hi - r.x.lo, h = r.y.hi - r.y.lo;
  const double per_px = std::max(w / std::max(1.0f, area.x), h / std::max(1.0f, area.y));
  const double cx = 0.5 * (r.x.lo + r.x.hi), cy = 0.5 * (r.y.lo + r.y.hi);
  r.x = {cx - 0.5 * per_px * area.x, cx + 0.5 * per_px * area.x};
  r.y = {cy - 0.5 * per_px * area.y, cy + 0.5 * per_px * area.y};
  return r;
}

void add_legend(const LocomotionFigureInput& in, Plot& plot) {
  plot.legend_entry("chassis path", kPathColour);
  plot.legend_entry("last cycle", kLastCycleColour);
  for (std::size_t i = 0; i < in.bodies.size(); ++i) {
    plot.legend_entry(in.bodies[i].label.c_str(), locomotion_body_colour(i), LegendMark::band);
  }
}

void draw_floor(const LocomotionFigureInput& in, Plot& plot) {
  // The bodies first, the path over them: a slow gait's path lies under its body.
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 o = plot.to_screen(0.0, 0.0), r = plot.to_screen(in.body_radius_m, 0.0);
  const float width_px = std::max(2.0f, 2.0f * std::fabs(r.x - o.x));
  for (std::size_t i = 0; i < in.bodies.size(); ++i) {
    std::vector<ImVec2> body;
    for (const auto& p : in.bodies[i].points) {
      body.push_back(plot.to_screen(p[0], p[1]));
    }
    if (body.empty()) {
      continue;
    }
    const ImU32 colour = locomotion_body_colour(i);
    dl->AddPolyline(body.data(), static_cast<int>(body.size()), colour, ImDrawFlags_None, width_px);
    // The head: a ring around the first point, so the direction of the body reads.
    dl->AddCircle(body.front(), 0.5f * width_px + 4.0f, colour, 0, 2.5f);
  }
  std::vector<ImVec2> line;
  for (const auto& p : in.path) {
    line.push_back(plot.to_screen(p[0], p[1]));
  }
  const std::size_t split = std::min(in.last_cycle_begin, line.size());
  dl->AddPolyline(line.data(), static_cast<int>(std::min(split + 1, line.size())), kPathColour,
                  ImDrawFlags_None, 2.0f);
  if (split < line.size()) {
    dl->AddPolyline(line.data() + split, static_cast<int>(line.size() - split), kLastCycleColour,
                    ImDrawFlags_None, 2.5f);
  }
}

// The plot area begin() leaves for these axes and this legend: measured in a frame thrown away.
ImVec2 plot_area(const LocomotionFigureInput& in, const FloorRange& r) {
  OffscreenFigure probe(in.width, in.height, "locomotion figure probe");
  ImGui::TextUnformatted(in.title.c_str());
  Plot plot;
  add_legend(in, plot);
  ImVec2 area(1, 1);
  if (plot.begin("floor", ImGui::GetContentRegionAvail(), {r.x.lo, r.x.hi, "x (m)"},
                 {r.y.lo, r.y.hi, "y (m)"})) {
    area = ImVec2(plot.area().max.x - plot.area().min.x, plot.area().max.y - plot.area().min.y);
    plot.end();
  }
  probe.finish();
  return area;
}

}  // namespace

RgbaImage render_locomotion_figure(const LocomotionFigureInput& in) {
  const FloorRange data = data_range(in);
  const FloorRange r = equal_scale(data, plot_area(in, data));
  OffscreenFigure figure(in.width, in.height, "locomotion figure");
  ImGui::TextUnformatted(in.title.c_str());
  Plot plot;
  add_legend(in, plot);
  if (plot.begin("floor", ImGui::GetContentRegionAvail(), {r.x.lo, r.x.hi, "x (m)"},
                 {r.y.lo, r.y.hi, "y (m)"})) {
    draw_floor(in, plot);
    plot.end();
  }
  return figure.finish();
}

}  // namespace gaittrust::render
