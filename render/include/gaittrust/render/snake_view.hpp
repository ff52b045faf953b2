#pragma once
// The 3D view of the snake at one phase, drawn on an ImGui draw list: modules as shaded boxes
// (painter's algorithm), the virtual chassis axes at its centre (x red, y green, z blue), the
// camera's view direction from the head, and optional ghost poses. Everything is shown in the
// chassis frame, so the body stays put while its shape changes. Under the body a ground grid (the
// chassis x-y plane at the body's underside, its spacing written bottom-left), in the corner an
// axis gizmo. Orthographic camera with orbit, pan and zoom.
#include <imgui.h>

#include <gaittrust/model/pose.hpp>
#include <gaittrust/render/orbit_camera.hpp>
#include <vector>

namespace gaittrust::render {

struct SnakeViewStyle {
  ImU32 module = IM_COL32(120, 150, 190, 255);
  ImU32 head = IM_COL32(235, 150, 60, 255);
  ImU32 background = IM_COL32(30, 32, 38, 255);
  float ghost_alpha = 0.22f;
  bool ground_grid = true;  // the chassis x-y plane under the body (ground_grid.hpp)
  bool axis_gizmo = true;   // the chassis frame's triad in the bottom-right corner
  // A robot from URDF: its links as segments between the chassis points (pose.chain.positions),
  // the points as dots, instead of module boxes.
  bool links_as_segments = false;
};

// What the workbench's Locomotion readout adds to the view (app/gui/locomotion_readout.hpp), in
// the frame of the pose's points (drawn, like the body, in the pose's chassis frame).
struct SnakeViewTravel {
  // The chassis' path (Play physics: the simulated body's own), a line through the body.
  std::vector<Eigen::Vector3d> path;
  // The direction of travel (unit; zero: none), an arrow from the chassis origin.
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  bool stale = false;  // the arrow faded: its run is of an older edit
};

// The mean distance between consecutive chassis points: a URDF robot's module length for the
// view's scale.
double mean_point_spacing_m(const GaitPose& pose);

// Draws into a region of `size` at the cursor; with `interactive`, mouse drags orbit (left), pan
// (right) and the wheel zooms. Ghosts are drawn faded behind the pose.
void draw_snake_view(const char* id, ImVec2 size, const GaitPose& pose,
                     const std::vector<const GaitPose*>& ghosts, double module_length_m,
                     OrbitCamera& camera, const SnakeViewStyle& style, bool interactive,
                     const SnakeViewTravel* travel = nullptr);

}  // namespace gaittrust::render
