#pragma once
// The figure of `gaittrust locomote --render F.png`: the floor seen from above (world x right,
// y up, one scale on both axes), the chassis' path over the run (the last cycle brighter) and the
// body at a few phases of the last cycle, each in its colour with its head marked. Rasterised on
// the CPU like every headless figure here (no display, no OpenGL).
#include <array>
#include <gaittrust/render/software_rasterizer.hpp>
#include <string>
#include <vector>

namespace gaittrust::render {

struct LocomotionFigureBody {
  std::string label;                          // "phase 0.25 (t = 3.25 s)"
  std::vector<std::array<double, 2>> points;  // floor x, y (m), head first
};

struct LocomotionFigureInput {
  std::string title;
  std::vector<std::array<double, 2>> path;  // the chassis origin on the floor, in time order
  std::size_t last_cycle_begin = 0;         // path[last_cycle_begin ..] is the last cycle
  std::vector<LocomotionFigureBody> bodies;
  double body_radius_m = 0.025;  // the bodies' drawn half-width
  int width = 1200, height = 900;
};

// The colour of body i (xy_figure's palette, so the figures agree).
ImU32 locomotion_body_colour(std::size_t index);

RgbaImage render_locomotion_figure(const LocomotionFigureInput& input);

}  // namespace gaittrust::render
