#include <algorithm>
#include <cmath>
#include <gaittrust/render/axis_gizmo.hpp>
#include <gaittrust/render/opaque_fill.hpp>
#include <gaittrust/render/pose_graph_view.hpp>
#include <tuple>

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

// One thing the layers draw, in draw order.
struct Primitive {
  enum Kind { edge, axes, axis_part, marker, highlight, ring } kind;
  ImVec2 a, b;  // a line's ends; a marker's corners; a ring's centre
  ImU32 color;
  float thickness;
};

// The pixels [x0, x1) x [y0, y1) of the view whose centres lie in the box (as the rasteriser
// fills a rectangle), counted from the view's first whole pixel and clipped to the view; empty
// when x0 >= x1 or y0 >= y1.
struct PixelBox {
  int x0, y0, x1, y1;
  bool empty() const { return x0 >= x1 || y0 >= y1; }
};

class Coverage {
 public:
  Coverage(ImVec2 view_min, ImVec2 view_max)
      : ox_(std::floor(view_min.x)),
        oy_(std::floor(view_min.y)),
        w_(std::max(1, static_cast<int>(std::ceil(view_max.x) - ox_))),
        h_(std::max(1, static_cast<int>(std::ceil(view_max.y) - oy_))) {
    covered_.assign(static_cast<std::size_t>(w_) * h_, 0);
  }
  PixelBox pixels_of(ImVec2 lo, ImVec2 hi) const {
    auto first = [](float v) { return static_cast<int>(std::ceil(v - 0.5f)); };
    return {std::max(0, first(lo.x - ox_)), std::max(0, first(lo.y - oy_)),
            std::min(w_, first(hi.x - ox_)), std::min(h_, first(hi.y - oy_))};
  }
  // The smallest box holding every pixel of `b` not yet covered (empty if there is none).
  PixelBox uncovered_part(const PixelBox& b) const {
    PixelBox u{b.x1, b.y1, b.x0, b.y0};
    for (int y = b.y0; y < b.y1; ++y) {
      const unsigned char* row = row_of(y);
      for (int x = b.x0; x < b.x1; ++x) {
        if (!row[x]) {
          u = {std::min(u.x0, x), std::min(u.y0, y), std::max(u.x1, x + 1), std::max(u.y1, y + 1)};
        }
      }
    }
    return u;
  }
  bool all_covered(const PixelBox& b) const {
    for (int y = b.y0; y < b.y1; ++y) {
      const unsigned char* row = row_of(y);
      if (std::find(row + b.x0, row + b.x1, 0) != row + b.x1) {
        return false;
      }
    }
    return true;
  }
  void cover(const PixelBox& b) {
    for (int y = b.y0; y < b.y1; ++y) {
      std::fill_n(row_of(y) + b.x0, b.x1 - b.x0, 1);
    }
  }
  // The box's pixels as a rectangle in screen coordinates (its edges on pixel edges).
  std::pair<ImVec2, ImVec2> rect_of(const PixelBox& b) const {
    return {ImVec2(ox_ + b.x0, oy_ + b.y0), ImVec2(ox_ + b.x1, oy_ + b.y1)};
  }

 private:
  unsigned char* row_of(int y) { return covered_.data() + static_cast<std::size_t>(y) * w_; }
  const unsigned char* row_of(int y) const {
    return covered_.data() + static_cast<std::size_t>(y) * w_;
  }
  float ox_, oy_;
  int w_, h_;
  std::vector<unsigned char> covered_;
};

// What shows of the primitives: walking back from the last drawn, a marker or line every pixel of
// which an opaque marker drawn after it covers is left out, and a marker's rows and columns that
// such markers cover are trimmed off (the picture is the same: markers are opaque, unblended
// rectangles). A line's pixels are taken as its box widened by its anti-aliased fringe, so only
// lines under markers go; lines never cover anything themselves. Returns which are drawn.
std::vector<bool> visible_primitives(std::vector<Primitive>& prims, ImVec2 view_min,
                                     ImVec2 view_max) {
  Coverage coverage(view_min, view_max);
  std::vector<bool> shown(prims.size(), true);
  for (std::size_t k = prims.size(); k-- > 0;) {
    Primitive& p = prims[k];
    if (p.kind == Primitive::ring || p.kind == Primitive::highlight) {
      continue;  // drawn on top of everything before them, covering nothing for certain
    }
    if (p.kind == Primitive::marker) {
      const PixelBox b = coverage.pixels_of(p.a, p.b);
      const PixelBox u = b.empty() ? b : coverage.uncovered_part(b);
      if (u.empty()) {
        shown[k] = false;
        continue;
      }
      std::tie(p.a, p.b) = coverage.rect_of(u);
      if ((p.color & IM_COL32_A_MASK) == IM_COL32_A_MASK) {
        coverage.cover(b);
      }
      continue;
    }
    const float r = 0.5f * p.thickness + 1.5f;
    const PixelBox b =
        coverage.pixels_of(ImVec2(std::min(p.a.x, p.b.x) - r, std::min(p.a.y, p.b.y) - r),
                           ImVec2(std::max(p.a.x, p.b.x) + r, std::max(p.a.y, p.b.y) + r));
    if (!b.empty() && coverage.all_covered(b)) {
      shown[k] = false;
    }
  }
  // A pose's three axes go together, as they were placed together.
  for (std::size_t k = 0; k + 2 < prims.size(); ++k) {
    if (prims[k].kind == Primitive::axes) {
      const bool any = shown[k] || shown[k + 1] || shown[k + 2];
      shown[k] = shown[k + 1] = shown[k + 2] = any;
    }
  }
  return shown;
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
  // Every layer's edges, axes and markers, in the order they are drawn. A faded layer's colours
  // are made opaque (blended once over the background), so whatever a later primitive covers
  // completely can be left out (below): with 20k poses looping over the same ground most
  // markers lie under newer ones, and llvmpipe pays for every covered pixel.
  auto solid = [&](ImU32 c, float alpha) {
    return alpha >= 1.0f ? c : blend_over(faded(c, alpha), style.background);
  };
  std::vector<Primitive> prims;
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
      const ImU32 edge = solid(layer.edge_color, layer.alpha);
      const ImU32 loop = solid(layer.loop_color, layer.alpha * 0.8f);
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
        prims.push_back({Primitive::edge, from, screen[b], is_loop ? loop : edge, 1.0f});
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
        colors[k] = solid(axis_colors[k], layer.alpha);
      }
      for (std::size_t i = 0; i < n; ++i) {
        const ImVec2 o = screen[i];
        if (!inside(o) || (last && distance2(*last, o) < spacing2)) {
          continue;
        }
        const Eigen::Matrix3d r = poses[i].orientation.toRotationMatrix();
        for (int k = 0; k < 3; ++k) {
          prims.push_back({k == 0 ? Primitive::axes : Primitive::axis_part, o,
                           at(poses[i].position + axis_length_m * r.col(k)), colors[k], 1.0f});
        }
        last = o;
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
        prims.push_back({Primitive::marker, ImVec2(o.x - m, o.y - m), ImVec2(o.x + m, o.y + m),
                         solid((*layer.marker_colors)[i], layer.alpha), 0.0f});
        last = o;
      }
    }
    if (layer.highlight && *layer.highlight < n) {
      const std::size_t i = *layer.highlight;
      const Eigen::Matrix3d r = poses[i].orientation.toRotationMatrix();
      for (int k = 0; k < 3; ++k) {
        prims.push_back({Primitive::highlight, screen[i],
                         at(poses[i].position + 4.0 * axis_length_m * r.col(k)), axis_colors[k],
                         3.0f});
      }
      prims.push_back({Primitive::ring, screen[i], screen[i], IM_COL32(255, 255, 255, 255), 2.0f});
    }
  }
  const std::vector<bool> shown = style.hide_covered ? visible_primitives(prims, min, max)
                                                     : std::vector<bool>(prims.size(), true);
  for (std::size_t k = 0; k < prims.size(); ++k) {
    const Primitive& p = prims[k];
    if (!shown[k]) {
      continue;
    }
    switch (p.kind) {
      case Primitive::marker:
        dl->AddRectFilled(p.a, p.b, p.color);
        ++stats.markers_drawn;
        break;
      case Primitive::ring:
        dl->AddCircle(p.a, 7.0f, p.color, 16, p.thickness);
        break;
      default:
        dl->AddLine(p.a, p.b, p.color, p.thickness);
        stats.edges_drawn += p.kind == Primitive::edge;
        stats.axes_drawn += p.kind == Primitive::axes;
        break;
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
