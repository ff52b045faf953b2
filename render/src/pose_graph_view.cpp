#include <algorithm>
#include <cmath>
#include <gaittrust/render/axis_gizmo.hpp>
#include <gaittrust/render/opaque_fill.hpp>
#include <gaittrust/render/pose_graph_view.hpp>

namespace gaittrust::render {

namespace {

ImU32 faded(ImU32 c, float alpha) {
  const auto a = static_cast<unsigned>(((c >> IM_COL32_A_SHIFT) & 0xFF) * alpha);
  return (c & ~IM_COL32_A_MASK) | (a << IM_COL32_A_SHIFT);
}

float distance2(ImVec2 a, ImVec2 b) {
  const float dx = a.x - b.x, dy = a.y - b.y;
  return dx * dx + dy * dy;
}

}  // namespace

SceneBounds bounds_of(const std::vector<const Trajectory*>& trajectories) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  bool any = false;
  for (const Trajectory* t : trajectories) {
    if (!t) {
      continue;
    }
    for (const auto& p : t->poses) {
      lo = lo.cwiseMin(p.position);
      hi = hi.cwiseMax(p.position);
      any = true;
    }
  }
  SceneBounds b;
  if (!any) {
    return b;
  }
  b.centre = 0.5 * (lo + hi);
  b.extent_m = std::max(1e-3, (hi - lo).maxCoeff());
  return b;
}

PoseGraphViewStats draw_pose_graph_view(const char* id, ImVec2 size,
                                        const std::vector<PoseGraphLayer>& layers,
                                        const SceneBounds& bounds, double axis_length_m,
                                        OrbitCamera& camera, const PoseGraphViewStyle& style,
                                        bool interactive, const ColourLegend* legend) {
  PoseGraphViewStats stats;
  const ImVec2 min = ImGui::GetCursorScreenPos();
  const ImVec2 max(min.x + size.x, min.y + size.y);
  ImGui::InvisibleButton(id, size,
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  if (interactive) {
    handle_orbit_input(camera);
  }
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect(min, max, true);
  fill_opaque(dl, min, max, style.background);
  const OrbitProjection view = make_projection(camera, min, size, bounds.extent_m * 1.1);
  auto at = [&](const Eigen::Vector3d& p) { return view.project(p - bounds.centre); };
  auto inside = [&](ImVec2 p) {
    return p.x >= min.x - 2 && p.x <= max.x + 2 && p.y >= min.y - 2 && p.y <= max.y + 2;
  };

  // The ground grid under everything: the world's z = 0 plane, lines through its origin
  // (docs/conventions.md), its spacing written bottom-left.
  draw_ground_grid(dl, view, GroundPlane{-bounds.centre}, min, max, style.grid);

  const ImU32 axis_colors[3] = {IM_COL32(235, 60, 60, 255), IM_COL32(60, 200, 70, 255),
                                IM_COL32(70, 120, 245, 255)};
  const float lod2 = style.lod_px * style.lod_px;
  // Maps first, under every graph: a point only where its pixel is still empty.
  {
    const int w = std::max(1, static_cast<int>(size.x)), h = std::max(1, static_cast<int>(size.y));
    std::vector<unsigned char> taken(static_cast<std::size_t>(w) * h, 0);
    for (const PoseGraphLayer& layer : layers) {
      if (!layer.map_points || !layer.map_colors) {
        continue;
      }
      for (std::size_t i = 0; i < layer.map_points->size(); ++i) {
        const ImVec2 q = at((*layer.map_points)[i]);
        const int x = static_cast<int>(q.x - min.x), y = static_cast<int>(q.y - min.y);
        if (x < 0 || y < 0 || x >= w || y >= h) {
          continue;
        }
        unsigned char& t = taken[static_cast<std::size_t>(y) * w + x];
        if (t) {
          continue;
        }
        t = 1;
        dl->AddRectFilled(ImVec2(min.x + x, min.y + y), ImVec2(min.x + x + 1, min.y + y + 1),
                          faded((*layer.map_colors)[i], layer.alpha));
        ++stats.map_points_drawn;
      }
    }
  }
  for (const PoseGraphLayer& layer : layers) {
    if (!layer.poses) {
      continue;
    }
    const auto& poses = layer.poses->poses;
    const std::size_t n = std::min(layer.visible, poses.size());
    std::vector<ImVec2> screen(n);
    for (std::size_t i = 0; i < n; ++i) {
      screen[i] = at(poses[i].position);
    }

    // Edges: loop edges all; sequential ones merged when shorter than the level of detail.
    if (layer.edges) {
      const ImU32 edge = faded(layer.edge_color, layer.alpha);
      const ImU32 loop = faded(layer.loop_color, layer.alpha * 0.8f);
      std::optional<ImVec2> last;
      for (std::size_t k = 0; k < layer.edges->size(); ++k) {
        const auto [a, b] = (*layer.edges)[k];
        if (a >= n || b >= n) {
          continue;
        }
        const bool is_loop = layer.loop && (*layer.loop)[k];
        if (!is_loop && last && b == a + 1 && distance2(*last, screen[b]) < lod2) {
          continue;
        }
        if (!inside(screen[a]) && !inside(screen[b])) {
          last.reset();
          continue;
        }
        const ImVec2 from = (!is_loop && last && b == a + 1) ? *last : screen[a];
        dl->AddLine(from, screen[b], is_loop ? loop : edge, 1.0f);
        ++stats.edges_drawn;
        if (!is_loop) {
          last = screen[b];
        }
      }
    }
    // Poses: axes (red x, green y, blue z) where they would not overlap the last drawn ones.
    const bool markers = layer.marker_colors && layer.marker_colors->size() >= n;
    const float axis_px = static_cast<float>(axis_length_m * view.scale);
    // Axes no longer than a marker's half width lie under the pose's own marker: not drawn.
    if (layer.axes && !(markers && axis_px <= style.marker_px)) {
      const float spacing2 = std::max(lod2, 0.25f * axis_px * axis_px);
      std::optional<ImVec2> last;
      ImU32 colors[3];
      for (int k = 0; k < 3; ++k) {
        colors[k] = faded(axis_colors[k], layer.alpha);
      }
      for (std::size_t i = 0; i < n; ++i) {
        const ImVec2 o = screen[i];
        if (!inside(o) || (last && distance2(*last, o) < spacing2)) {
          continue;
        }
        const Eigen::Matrix3d r = poses[i].orientation.toRotationMatrix();
        for (int k = 0; k < 3; ++k) {
          dl->AddLine(o, at(poses[i].position + axis_length_m * r.col(k)), colors[k], 1.0f);
        }
        last = o;
        ++stats.axes_drawn;
      }
    }
    if (markers) {
      const float m = style.marker_px;
      std::optional<ImVec2> last;
      for (std::size_t i = 0; i < n; ++i) {
        const ImVec2 o = screen[i];
        if (!inside(o) || (last && distance2(*last, o) < lod2)) {
          continue;
        }
        dl->AddRectFilled(ImVec2(o.x - m, o.y - m), ImVec2(o.x + m, o.y + m),
                          faded((*layer.marker_colors)[i], layer.alpha));
        last = o;
        ++stats.markers_drawn;
      }
    }
    if (layer.highlight && *layer.highlight < n) {
      const std::size_t i = *layer.highlight;
      const Eigen::Matrix3d r = poses[i].orientation.toRotationMatrix();
      for (int k = 0; k < 3; ++k) {
        dl->AddLine(screen[i], at(poses[i].position + 4.0 * axis_length_m * r.col(k)),
                    axis_colors[k], 3.0f);
      }
      dl->AddCircle(screen[i], 7.0f, IM_COL32(255, 255, 255, 255), 16, 2.0f);
    }
  }
  draw_axis_gizmo(dl, view, max);
  if (legend) {
    draw_colour_legend(dl, *legend, min, max);
  }
  dl->PopClipRect();
  return stats;
}

}  // namespace gaittrust::render
