#pragma once
// The ground grid of the 3D views (snake, pose graph): lines on a plane at a round spacing (1, 2
// or 5 times a power of ten) chosen from the view's scale, light so that it never hides what is
// drawn over it, faded out as the plane turns edge-on, and its spacing written in the view's
// bottom-left corner over a bar one spacing long. The plane is the one the orbit camera turns
// around (normal = the view frame's z, docs/conventions.md): its right vector lies in it, so a
// horizontal bar on the screen has the length it has on the plane.
#include <imgui.h>

#include <Eigen/Core>
#include <cstddef>
#include <gaittrust/render/orbit_camera.hpp>

namespace gaittrust::render {

// The round spacing nearest (by ratio) to target_px on the screen at pixels_per_m.
double grid_step_m(double pixels_per_m, double target_px = 30.0);

// "grid 0.1 m", "grid 20 m", "grid 5 mm" (below 1 cm): the spacing as the view shows it.
void format_grid_label(double step_m, char* out, std::size_t size);

// A plane in the view's coordinates (the ones OrbitProjection::project takes): grid lines pass
// through `origin` along the orthonormal in-plane directions u and v.
struct GroundPlane {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d u = Eigen::Vector3d::UnitX(), v = Eigen::Vector3d::UnitY();
};

// The lines that cross the screen region [min, max]: origin + i step u for i in [i0, i1], and
// origin + j step v for j in [j0, j1], at most max_lines each way (the ones nearest the middle
// of the screen). Empty (i0 > i1) when the plane is seen edge-on.
struct GridLines {
  long i0 = 0, i1 = -1, j0 = 0, j1 = -1;
  double u_lo = 0, u_hi = 0, v_lo = 0, v_hi = 0;  // the lines' extent on the plane, metres
};
GridLines visible_grid_lines(const OrbitProjection& view, const GroundPlane& plane, ImVec2 min,
                             ImVec2 max, double step_m, long max_lines);

struct GroundGridStyle {
  ImU32 line = IM_COL32(62, 68, 80, 255);
  ImU32 origin_line = IM_COL32(88, 96, 112, 255);  // the two lines through the plane's origin
  ImU32 label = IM_COL32(200, 200, 205, 255);
  float target_px = 30.0f;  // at a 16 px font: scaled with the font (the UI scale)
  long max_lines = 80;
};

// Draws the grid (1 px lines) and its label into [min, max] (the caller clips); returns the
// spacing. Needs an ImGui frame (the font size scales the target spacing and the label).
double draw_ground_grid(ImDrawList* dl, const OrbitProjection& view, const GroundPlane& plane,
                        ImVec2 min, ImVec2 max, const GroundGridStyle& style = {});

}  // namespace gaittrust::render
