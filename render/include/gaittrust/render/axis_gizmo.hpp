#pragma once
// The axis gizmo of the 3D views: a small x (red), y (green), z (blue) triad in the bottom-right
// corner that turns with the orbit camera, so the view's frame can be read at any angle (the
// snake view's chassis frame, the pose graph's world frame). Axes pointing away from the viewer
// are drawn first and dimmer.
#include <imgui.h>

#include <array>
#include <gaittrust/render/orbit_camera.hpp>

namespace gaittrust::render {

// One unit axis on the screen: its direction in pixels per pixel of length (x right, y down, so
// a unit axis in the screen plane has dx^2 + dy^2 = 1) and its depth (+1 toward the viewer).
struct GizmoAxis {
  int axis = 0;  // 0 x, 1 y, 2 z
  float dx = 0, dy = 0;
  double depth = 0;
};

// The three axes under `view`, ordered back to front (drawing order).
std::array<GizmoAxis, 3> gizmo_axes(const OrbitProjection& view);

// Draws the gizmo with its centre `length_px` and a margin in from the bottom-right corner max
// (length 0: 1.6 times the font size, so it follows the UI scale). Needs an ImGui frame.
void draw_axis_gizmo(ImDrawList* dl, const OrbitProjection& view, ImVec2 max,
                     float length_px = 0.0f);

}  // namespace gaittrust::render
