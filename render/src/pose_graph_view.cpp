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

namespace {

const ImU32 kAxisColors[3] = {IM_COL32(235, 60, 60, 255), IM_COL32(60, 200, 70, 255),
                              IM_COL32(70, 120, 245, 255)};

// Where the scene lands on screen: the view's rectangle and the projection into it.
struct ViewPlacement {
  ImVec2 min, max;
  OrbitProjection view;
  Eigen::Vector3d centre;
  ImVec2 at(const Eigen::Vector3d& p) const { return view.project(p - centre); }
  bool inside(ImVec2 p) const {
    return p.x >= min.x - 2 && p.x <= max.x + 2 && p.y >= min.y - 2 && p.y <= max.y + 2;
  }
};

// Maps first, under every graph: a point only where its pixel is still empty.
void draw_maps(ImDrawList* dl, const std::vector<PoseGraphLayer>& layers, const ViewPlacement& v,
               ImVec2 size, PoseGraphViewStats& stats) {
  const int w = std::max(1, static_cast<int>(size.x)), h = std::max(1, static_cast<int>(size.y));
  std::vector<unsigned char> taken(static_cast<std::size_t>(w) * h, 0);
  for (const PoseGraphLayer& layer : layers) {
    if (!layer.map_points || !layer.map_colors) {
      continue;
    }
    for (std::size_t i = 0; i < layer.map_points->size(); ++i) {
      const ImVec2 q = v.at((*layer.map_points)[i]);
      const int x = static_cast<int>(q.x - v.min.x), y = static_cast<int>(q.y - v.min.y);
      if (x < 0 || y < 0 || x >= w || y >= h) {
        continue;
      }
      unsigned char& t = taken[static_cast<std::size_t>(y) * w + x];
      if (t) {
        continue;
      }
      t = 1;
      dl->AddRectFilled(ImVec2(v.min.x + x, v.min.y + y), ImVec2(v.min.x + x + 1, v.min.y + y + 1),
                        faded((*layer.map_colors)[i], layer.alpha));
      ++stats.map_points_drawn;
    }
  }
}

// One layer's primitives. A faded layer's colours are made opaque (blended once over the
// background), so whatever a later primitive covers completely can be left out.
class LayerPrimitives {
 public:
  LayerPrimitives(const PoseGraphLayer& layer, const ViewPlacement& v, double axis_length_m,
                  const PoseGraphViewStyle& style, std::vector<Primitive>& prims)
      : layer_(layer),
        poses_(layer.poses->poses),
        v_(v),
        axis_length_m_(axis_length_m),
        style_(style),
        lod2_(style.lod_px * style.lod_px),
        prims_(prims) {
    const std::size_t n = std::min(layer.visible, poses_.size());
    screen_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      screen_[i] = v.at(poses_[i].position);
    }
  }

  void add() {
    if (layer_.edges) {
      add_edges();
    }
    const bool markers = layer_.marker_colors && layer_.marker_colors->size() >= screen_.size();
    const float axis_px = static_cast<float>(axis_length_m_ * v_.view.scale);
    // Axes no longer than a marker's half width lie under the pose's own marker: not drawn.
    if (layer_.axes && !(markers && axis_px <= style_.marker_px)) {
      add_axes(axis_px);
    }
    if (markers) {
      add_markers();
    }
    if (layer_.highlight && *layer_.highlight < screen_.size()) {
      add_highlight(*layer_.highlight);
    }
  }

 private:
  ImU32 solid(ImU32 c, float alpha) const {
    return alpha >= 1.0f ? c : blend_over(faded(c, alpha), style_.background);
  }

  // Edges: loop edges all; sequential ones merged when shorter than the level of detail.
  void add_edges() {
    const std::size_t n = screen_.size();
    const ImU32 edge = solid(layer_.edge_color, layer_.alpha);
    const ImU32 loop = solid(layer_.loop_color, layer_.alpha * 0.8f);
    std::optional<ImVec2> last;
    for (std::size_t k = 0; k < layer_.edges->size(); ++k) {
      const auto [a, b] = (*layer_.edges)[k];
      if (a >= n || b >= n) {
        continue;
      }
      const bool is_loop = layer_.loop && (*layer_.loop)[k];
      if (!is_loop && last && b == a + 1 && distance2(*last, screen_[b]) < lod2_) {
        continue;
      }
      if (!v_.inside(screen_[a]) && !v_.inside(screen_[b])) {
        last.reset();
        continue;
      }
      const ImVec2 from = (!is_loop && last && b == a + 1) ? *last : screen_[a];
      prims_.push_back({Primitive::edge, from, screen_[b], is_loop ? loop : edge, 1.0f});
      if (!is_loop) {
        last = screen_[b];
      }
    }
  }

  // Poses: axes (red x, green y, blue z) where they would not overlap the last drawn ones.
  void add_axes(float axis_px) {
    const float spacing2 = std::max(lod2_, 0.25f * axis_px * axis_px);
    std::optional<ImVec2> last;
    ImU32 colors[3];
    for (int k = 0; k < 3; ++k) {
      colors[k] = solid(kAxisColors[k], layer_.alpha);
    }
    for (std::size_t i = 0; i < screen_.size(); ++i) {
      const ImVec2 o = screen_[i];
      if (!v_.inside(o) || (last && distance2(*last, o) < spacing2)) {
        continue;
      }
      const Eigen::Matrix3d r = poses_[i].orientation.toRotationMatrix();
      for (int k = 0; k < 3; ++k) {
        prims_.push_back({k == 0 ? Primitive::axes : Primitive::axis_part, o,
                          v_.at(poses_[i].position + axis_length_m_ * r.col(k)), colors[k], 1.0f});
      }
      last = o;
    }
  }

  void add_markers() {
    const float m = style_.marker_px;
    std::optional<ImVec2> last;
    for (std::size_t i = 0; i < screen_.size(); ++i) {
      const ImVec2 o = screen_[i];
      if (!v_.inside(o) || (last && distance2(*last, o) < lod2_)) {
        continue;
      }
      prims_.push_back({Primitive::marker, ImVec2(o.x - m, o.y - m), ImVec2(o.x + m, o.y + m),
                        solid((*layer_.marker_colors)[i], layer_.alpha), 0.0f});
      last = o;
    }
  }

  // The marked pose: large axes in a ring.
  void add_highlight(std::size_t i) {
    const Eigen::Matrix3d r = poses_[i].orientation.toRotationMatrix();
    for (int k = 0; k < 3; ++k) {
      prims_.push_back({Primitive::highlight, screen_[i],
                        v_.at(poses_[i].position + 4.0 * axis_length_m_ * r.col(k)), kAxisColors[k],
                        3.0f});
    }
    prims_.push_back({Primitive::ring, screen_[i], screen_[i], IM_COL32(255, 255, 255, 255), 2.0f});
  }

  const PoseGraphLayer& layer_;
  const std::vector<StampedPose>& poses_;
  const ViewPlacement& v_;
  double axis_length_m_;
  const PoseGraphViewStyle& style_;
  float lod2_;
  std::vector<Primitive>& prims_;
  std::vector<ImVec2> screen_;
};

void draw_primitives(ImDrawList* dl, const std::vector<Primitive>& prims,
                     const std::vector<bool>& shown, PoseGraphViewStats& stats) {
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
}

}  // namespace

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
  const ViewPlacement v{min, max, make_projection(camera, min, size, bounds.extent_m * 1.1),
                        bounds.centre};

  // The ground grid under everything: the world's z = 0 plane, lines through its origin
  // (docs/conventions.md), its spacing written bottom-left.
  draw_ground_grid(dl, v.view, GroundPlane{-bounds.centre}, min, max, style.grid);
  draw_maps(dl, layers, v, size, stats);
  // Every layer's edges, axes and markers, in the order they are drawn: with 20k poses looping
  // over the same ground most markers lie under newer ones, and llvmpipe pays for every covered
  // pixel, so what is covered completely is left out.
  std::vector<Primitive> prims;
  for (const PoseGraphLayer& layer : layers) {
    if (layer.poses) {
      LayerPrimitives(layer, v, axis_length_m, style, prims).add();
    }
  }
  const std::vector<bool> shown = style.hide_covered ? visible_primitives(prims, min, max)
                                                     : std::vector<bool>(prims.size(), true);
  draw_primitives(dl, prims, shown, stats);
  draw_axis_gizmo(dl, v.view, max);
  if (legend) {
    draw_colour_legend(dl, *legend, min, max);
  }
  dl->PopClipRect();
  return stats;
}

}  // namespace gaittrust::render
