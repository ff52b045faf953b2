#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gaittrust/render/colormap.hpp>
#include <gaittrust/render/error_figure.hpp>
#include <gaittrust/render/figure.hpp>
#include <gaittrust/render/plot_widget.hpp>

#include "data_range.hpp"
#include "offscreen_figure.hpp"

namespace gaittrust::render {

namespace {

void draw_plane(const ErrorFigureInput& in, ImVec2 size) {
  DataRange rx, ry;
  for (const auto* pts : {&in.reference, &in.estimate}) {
    for (const auto& p : *pts) {
      rx.add(p[0]);
      ry.add(p[1]);
    }
  }
  rx.pad(0.05);
  ry.pad(0.05);
  // Equal scale on both axes: widen the narrower range to the panel's aspect.
  const double aspect = std::max(1.0f, size.x - 80.0f) / std::max(1.0f, size.y - 60.0f);
  const double w = rx.hi - rx.lo, h = ry.hi - ry.lo;
  if (w / h < aspect) {
    const double extra = (h * aspect - w) / 2;
    rx.lo -= extra;
    rx.hi += extra;
  } else {
    const double extra = (w / aspect - h) / 2;
    ry.lo -= extra;
    ry.hi += extra;
  }
  Plot plot;
  if (!plot.begin("plane", size, {rx.lo, rx.hi, in.plane_x_label},
                  {ry.lo, ry.hi, in.plane_y_label})) {
    return;
  }
  ImDrawList* dl = ImGui::GetWindowDrawList();
  std::vector<ImVec2> ref;
  for (const auto& p : in.reference) {
    ref.push_back(plot.to_screen(p[0], p[1]));
  }
  dl->AddPolyline(ref.data(), static_cast<int>(ref.size()), IM_COL32(170, 170, 170, 255),
                  ImDrawFlags_None, 1.5f);
  const std::size_t offset = in.estimate.size() - std::min(in.estimate.size(), in.error.size());
  const double span = in.max > in.min ? in.max - in.min : 1.0;
  for (std::size_t i = 1; i < in.estimate.size(); ++i) {
    const std::size_t k = i - offset;
    const double e = k < in.error.size() ? in.error[k] : in.min;
    dl->AddLine(plot.to_screen(in.estimate[i - 1][0], in.estimate[i - 1][1]),
                plot.to_screen(in.estimate[i][0], in.estimate[i][1]), viridis((e - in.min) / span),
                2.5f);
  }
  if (!in.estimate.empty()) {
    dl->AddCircleFilled(plot.to_screen(in.estimate.front()[0], in.estimate.front()[1]), 5.0f,
                        IM_COL32(255, 255, 255, 255));
  }
  plot.end();
}

void draw_colour_bar(const ErrorFigureInput& in, ImVec2 size) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  ImGui::Dummy(size);
  const float bar_w = size.x * 0.6f;
  const int steps = 64;
  for (int s = 0; s < steps; ++s) {
    const float x0 = p.x + bar_w * s / steps, x1 = p.x + bar_w * (s + 1) / steps + 1;
    dl->AddRectFilled(ImVec2(x0, p.y), ImVec2(x1, p.y + size.y * 0.5f),
                      viridis(static_cast<double>(s) / (steps - 1)));
  }
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s: %.4g .. %.4g   estimate coloured by error, reference grey",
                in.error_label.c_str(), in.min, in.max);
  dl->AddText(ImVec2(p.x, p.y + size.y * 0.55f), ImGui::GetColorU32(ImGuiCol_Text), buf);
}

void draw_error(const ErrorFigureInput& in, ImVec2 size) {
  DataRange rx, ry;
  for (double x : in.error_x) {
    rx.add(x);
  }
  ry.add(0.0);
  for (double e : in.error) {
    ry.add(e);
  }
  ry.add(in.mean + in.std);
  rx.pad(0.0);
  ry.pad(0.05);
  Plot plot;
  if (!plot.begin("error", size, {rx.lo, rx.hi, in.error_x_label},
                  {ry.lo, ry.hi, in.error_label})) {
    return;
  }
  ImDrawList* dl = ImGui::GetWindowDrawList();
  // The band mean +- std, then the statistics, then the error itself on top.
  dl->AddRectFilled(plot.to_screen(rx.lo, in.mean + in.std),
                    plot.to_screen(rx.hi, std::max(ry.lo, in.mean - in.std)),
                    IM_COL32(120, 120, 140, 70));
  const struct {
    const char* name;
    double value;
    ImU32 color;
  } lines[] = {{"rmse", in.rmse, IM_COL32(230, 80, 70, 255)},
               {"median", in.median, IM_COL32(90, 200, 90, 255)},
               {"mean", in.mean, IM_COL32(80, 150, 240, 255)}};
  float label_y = plot.to_screen(rx.lo, ry.hi).y + 4;
  char buf[96];
  for (const auto& l : lines) {
    const float y = plot.to_screen(rx.lo, l.value).y;
    dl->AddLine(ImVec2(plot.to_screen(rx.lo, 0).x, y), ImVec2(plot.to_screen(rx.hi, 0).x, y),
                l.color, 1.5f);
    std::snprintf(buf, sizeof buf, "%s %.6g", l.name, l.value);
    const float w = ImGui::CalcTextSize(buf).x;
    dl->AddText(ImVec2(plot.to_screen(rx.hi, 0).x - w - 6, label_y), l.color, buf);
    label_y += ImGui::GetFontSize() + 2;
  }
  std::snprintf(buf, sizeof buf, "std %.6g (band: mean +- std)", in.std);
  const float w = ImGui::CalcTextSize(buf).x;
  dl->AddText(ImVec2(plot.to_screen(rx.hi, 0).x - w - 6, label_y), IM_COL32(180, 180, 200, 255),
              buf);
  std::vector<ImVec2> pts;
  pts.reserve(in.error.size());
  for (std::size_t i = 0; i < in.error.size() && i < in.error_x.size(); ++i) {
    pts.push_back(plot.to_screen(in.error_x[i], in.error[i]));
  }
  dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), IM_COL32(240, 240, 240, 255),
                  ImDrawFlags_None, 1.5f);
  plot.end();
}

}  // namespace

RgbaImage render_error_figure(const ErrorFigureInput& in) {
  OffscreenFigure figure(in.width, in.height, "error figure", true);
  ImGui::TextUnformatted(in.title.c_str());
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float spacing = ImGui::GetStyle().ItemSpacing.x;
  const float half = (avail.x - spacing) / 2;
  const float bar_h = ImGui::GetFontSize() * 2.4f;
  ImGui::BeginGroup();
  draw_plane(in, ImVec2(half, avail.y - bar_h - ImGui::GetStyle().ItemSpacing.y));
  draw_colour_bar(in, ImVec2(half, bar_h));
  ImGui::EndGroup();
  ImGui::SameLine();
  draw_error(in, ImVec2(half, avail.y));
  return figure.finish();
}

}  // namespace gaittrust::render
