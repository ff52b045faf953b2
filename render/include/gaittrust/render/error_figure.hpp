#pragma once
// The figure of `gaittrust ape|rpe ... --plot F.png` (evo's two plots side by side): the
// trajectories in a plane, the estimate coloured by its error (viridis, min to max), and the error
// over time (or index) with its rmse, median and mean and the band mean +- std. Rasterised on the
// CPU like every headless figure here (no display, no OpenGL).
#include <array>
#include <gaittrust/render/software_rasterizer.hpp>
#include <string>
#include <vector>

namespace gaittrust::render {

struct ErrorFigureInput {
  std::string title;        // evo's title, may hold line breaks
  std::string error_label;  // "APE (m)"
  std::string plane_x_label = "x (m)", plane_y_label = "y (m)";
  std::vector<std::array<double, 2>> reference, estimate;  // in the plot plane
  // One per estimate point, or one fewer (RPE: no error at the first pose); the estimate segment
  // ending at a point takes that point's colour.
  std::vector<double> error;
  std::vector<double> error_x;  // the x of each error (seconds from start, or the index)
  std::string error_x_label = "t (s)";
  double rmse = 0, mean = 0, median = 0, std = 0, min = 0, max = 0;
  int width = 1600, height = 800;
};

RgbaImage render_error_figure(const ErrorFigureInput& input);

}  // namespace gaittrust::render
