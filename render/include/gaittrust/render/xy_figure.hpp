#pragma once
// An x/y figure for the docs (`gaittrust plot`): panels in a grid, each with series of points
// (a marker at each point, an error bar where one is given, the points joined in x order), one
// colour per series, the same in every panel, and a legend. Rasterised on the CPU like every
// headless figure here (no display, no OpenGL).
#include <gaittrust/render/software_rasterizer.hpp>
#include <string>
#include <vector>

namespace gaittrust::render {

struct XyPoint {
  double x = 0, y = 0;
  double err = 0;  // half-length of the error bar; 0: none
};

struct XySeries {
  std::string name;
  std::vector<XyPoint> points;
};

struct XyPanel {
  std::string title;
  std::vector<XySeries> series;  // series i of every panel is the same quantity (and colour)
};

struct XyFigureInput {
  std::string title, x_label, y_label;
  std::vector<XyPanel> panels;
  int columns = 2;     // panels per row
  double dodge = 0.0;  // series i is drawn shifted by (i - (n - 1) / 2) * dodge * the x range
  int width = 1200, height = 800;
};

// The colour of series i (a fixed palette of 8, then again): the legend's and the markers'.
ImU32 xy_series_colour(std::size_t index);

RgbaImage render_xy_figure(const XyFigureInput& input);

}  // namespace gaittrust::render
