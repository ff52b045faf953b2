#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gaittrust/render/ground_grid.hpp>

namespace gaittrust::render {

namespace {

// 10^p, exact for the small powers a view needs (1/10^-p keeps 0.1, 0.01 ... correctly rounded).
double power_of_ten(int p) {
  return p >= 0 ? std::pow(10.0, p) : 1.0 / std::pow(10.0, -p);
}

ImU32 with_alpha(ImU32 c, double alpha) {
  const auto a = static_cast<unsigned>(std::lround(((c >> IM_COL32_A_SHIFT) & 0xFF) * alpha));
  return (c & ~IM_COL32_A_MASK) | (a << IM_COL32_A_SHIFT);
}

}  // namespace

double grid_step_m(double pixels_per_m, double target_px) {
  const double target_m = target_px / std::max(pixels_per_m, 1e-300);
  const int p = static_cast<int>(std::floor(std::log10(target_m)));
  double best = power_of_ten(p), best_ratio = 1e300;
  // Candidates around the target, compared by ratio (a log scale: 1.4 too big is as far as 1.4
  // too small).
  for (int q = p - 1; q <= p + 1; ++q) {
    for (int m : {1, 2, 5}) {
      const double s = m * power_of_ten(q);
      const double ratio = std::max(s / target_m, target_m / s);
      if (ratio < best_ratio) {
        best = s;
        best_ratio = ratio;
      }
    }
  }
  return best;
}

void format_grid_label(double step_m, char* out, std::size_t size) {
  if (step_m < 0.01) {
    std::snprintf(out, size, "grid %g mm", step_m * 1000.0);
  } else {
    std::snprintf(out, size, "grid %g m", step_m);
  }
}

GridLines visible_grid_lines(const OrbitProjection& view, const GroundPlane& plane, ImVec2 min,
                             ImVec2 max, double step_m, long max_lines) {
  GridLines g;
  const Eigen::Vector3d n = plane.u.cross(plane.v);
  const double facing = n.dot(view.toward);
  if (std::abs(facing) < 1e-3 || step_m <= 0.0 || max_lines < 1) {
    return g;
  }
  // Each corner of the region, back along the view direction onto the plane, in plane metres.
  auto on_plane = [&](float sx, float sy) {
    const double a = (sx - view.centre.x) / view.scale, b = -(sy - view.centre.y) / view.scale;
    const Eigen::Vector3d s = a * view.right + b * view.up;
    const double t = n.dot(plane.origin - s) / facing;
    const Eigen::Vector3d d = s + t * view.toward - plane.origin;
    return Eigen::Vector2d(d.dot(plane.u), d.dot(plane.v));
  };
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = -lo;
  for (const ImVec2 c : {min, ImVec2(max.x, min.y), max, ImVec2(min.x, max.y)}) {
    const Eigen::Vector2d q = on_plane(c.x, c.y);
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  const Eigen::Vector2d mid = on_plane(0.5f * (min.x + max.x), 0.5f * (min.y + max.y));
  // Lines k step in [lo, hi]; at most max_lines of them, around the middle of the screen.
  auto range = [&](double l, double h, double m, long& k0, long& k1, double& e0, double& e1) {
    k0 = static_cast<long>(std::ceil(l / step_m));
    k1 = static_cast<long>(std::floor(h / step_m));
    e0 = l;
    e1 = h;
    if (k1 - k0 + 1 > max_lines) {
      const long first = static_cast<long>(std::lround(m / step_m)) - max_lines / 2;
      k0 = std::max(k0, first);
      k1 = std::min(k1, k0 + max_lines - 1);
      e0 = std::max(l, (k0 - 0.5) * step_m);
      e1 = std::min(h, (k1 + 0.5) * step_m);
    }
  };
  range(lo.x(), hi.x(), mid.x(), g.i0, g.i1, g.u_lo, g.u_hi);
  range(lo.y(), hi.y(), mid.y(), g.j0, g.j1, g.v_lo, g.v_hi);
  return g;
}

double draw_ground_grid(ImDrawList* dl, const OrbitProjection& view, const GroundPlane& plane,
                        ImVec2 min, ImVec2 max, const GroundGridStyle& style) {
  // The target spacing and the label's place follow the UI scale (target_px at a 16 px font).
  const float font = ImGui::GetFontSize();
  const double step = grid_step_m(view.scale, style.target_px * font / 16.0f);
  // Full strength from 25 degrees of elevation over the plane, gone below about 6 degrees, where
  // the lines would crowd into a band.
  const double facing = std::abs(plane.u.cross(plane.v).dot(view.toward));
  const double fade = std::clamp((facing - 0.1) / 0.32, 0.0, 1.0);
  if (fade > 0.0) {
    const GridLines g = visible_grid_lines(view, plane, min, max, step, style.max_lines);
    const ImU32 line = with_alpha(style.line, fade), axis = with_alpha(style.origin_line, fade);
    auto at = [&](double a, double b) {
      return view.project(plane.origin + a * plane.u + b * plane.v);
    };
    // Without anti-aliasing: a 1 px line is then a 1 px quad instead of a 3 px one with its
    // fringe, a third of the pixels the rasteriser shades (the grid crosses the whole view).
    const ImDrawListFlags flags = dl->Flags;
    dl->Flags &= ~ImDrawListFlags_AntiAliasedLines;
    for (long i = g.i0; i <= g.i1; ++i) {
      dl->AddLine(at(i * step, g.v_lo), at(i * step, g.v_hi), i == 0 ? axis : line, 1.0f);
    }
    for (long j = g.j0; j <= g.j1; ++j) {
      dl->AddLine(at(g.u_lo, j * step), at(g.u_hi, j * step), j == 0 ? axis : line, 1.0f);
    }
    dl->Flags = flags;
  }
  // The label over a bar one spacing long, bottom-left.
  char label[32];
  format_grid_label(step, label, sizeof label);
  const float px = static_cast<float>(step * view.scale);
  const ImVec2 a(min.x + 0.75f * font, max.y - 0.9f * font);
  dl->AddLine(a, ImVec2(a.x + std::min(px, 0.5f * (max.x - min.x)), a.y), style.label, 2.0f);
  dl->AddText(ImVec2(a.x, a.y - 1.1f * font), style.label, label);
  return step;
}

}  // namespace gaittrust::render
