#pragma once
// A pose graph or trajectory in 3D (orbit camera, or from the top or the front), as the paper's
// Fig. 7: each pose as small red-green-blue axes, edges as lines, loop edges in their own colour,
// and optionally a coloured marker per pose (phase, trust or error). Several layers share one view
// (unfiltered faded under filtered; a faded layer's colours are blended once over the background,
// so where its poses overlap the newest shows, not a sum). Dense graphs are drawn with a
// screen-space level of detail: a pose's axes and a sequential edge are skipped when they would
// land within a pixel or two of the last one drawn, and whatever newer markers cover completely is
// not drawn at all, so the cost follows what is visible rather than the pose count.
#include <imgui.h>

#include <Eigen/Core>
#include <gaittrust/render/colour_legend.hpp>
#include <gaittrust/render/ground_grid.hpp>
#include <gaittrust/render/orbit_camera.hpp>
#include <gaittrust/slam/trajectory.hpp>
#include <optional>
#include <vector>

namespace gaittrust::render {

struct PoseGraphLayer {
  const Trajectory* poses = nullptr;                                        // time order
  const std::vector<std::pair<std::size_t, std::size_t>>* edges = nullptr;  // pose indices
  const std::vector<bool>* loop = nullptr;                                  // per edge
  const std::vector<ImU32>* marker_colors = nullptr;                        // per pose, optional
  ImU32 edge_color = IM_COL32(200, 200, 210, 255);
  ImU32 loop_color = IM_COL32(240, 170, 40, 255);
  float alpha = 1.0f;
  bool axes = true;
  std::size_t visible = static_cast<std::size_t>(-1);  // poses [0, visible) are drawn (timeline)
  std::optional<std::size_t> highlight;                // drawn large
  // A point map drawn under the graph (one pixel a point, each pixel once).
  const std::vector<Eigen::Vector3d>* map_points = nullptr;
  const std::vector<ImU32>* map_colors = nullptr;
};

struct PoseGraphViewStyle {
  ImU32 background = IM_COL32(30, 32, 38, 255);
  GroundGridStyle grid;
  float marker_px = 2.5f;
  float lod_px = 1.5f;  // minimum screen distance between drawn axes / edge ends
  // Leave out what later markers cover completely (same picture, fewer pixels to fill); off only
  // to compare against.
  bool hide_covered = true;
};

// The box the layers occupy: its centre and its largest side (at least 1 mm).
struct SceneBounds {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double extent_m = 1.0;
};
SceneBounds bounds_of(const std::vector<const Trajectory*>& trajectories);

// What was drawn, for the status line and for tests.
struct PoseGraphViewStats {
  std::size_t axes_drawn = 0, edges_drawn = 0, markers_drawn = 0, map_points_drawn = 0;
};

// axis_length_m: the length of each pose's axes. Under the layers the ground grid (the world's
// z = 0 plane, ground_grid.hpp), over them the axis gizmo and, when given, the legend of the
// markers' colours. Returns what was drawn.
PoseGraphViewStats draw_pose_graph_view(const char* id, ImVec2 size,
                                        const std::vector<PoseGraphLayer>& layers,
                                        const SceneBounds& bounds, double axis_length_m,
                                        OrbitCamera& camera, const PoseGraphViewStyle& style,
                                        bool interactive, const ColourLegend* legend = nullptr);

}  // namespace gaittrust::render
