#include <algorithm>
#include <cmath>
#include <gaittrust/render/axis_gizmo.hpp>
#include <gaittrust/render/ground_grid.hpp>
#include <gaittrust/render/opaque_fill.hpp>
#include <gaittrust/render/snake_view.hpp>
#include <numbers>

namespace gaittrust::render {

namespace {

ImU32 shade(ImU32 color, double light, float alpha) {
  const double k = 0.35 + 0.65 * std::clamp(light, 0.0, 1.0);
  auto ch = [&](int shift) { return static_cast<int>(((color >> shift) & 0xFF) * k); };
  const int a = static_cast<int>(((color >> IM_COL32_A_SHIFT) & 0xFF) * alpha);
  return IM_COL32(ch(IM_COL32_R_SHIFT), ch(IM_COL32_G_SHIFT), ch(IM_COL32_B_SHIFT), a);
}

// Half the sides of a module's box (its long side along the module's z).
Eigen::Vector3d module_half_extents(double len) {
  return Eigen::Vector3d(0.32 * len, 0.32 * len, 0.46 * len);
}

// The lowest point (chassis z) of the pose's module boxes: where the ground grid goes.
double lowest_z(const GaitPose& pose, const Eigen::Vector3d& half) {
  const Eigen::Matrix3d vt = pose.chassis.axes.transpose();
  double z = 1e300;
  for (std::size_t m = 0; m < pose.chain.positions.size(); ++m) {
    const Eigen::Vector3d c = vt * (pose.chain.positions[m] - pose.chassis.origin);
    const Eigen::Matrix3d a = vt * pose.chain.rotations[m];
    z = std::min(z, c.z() - a.row(2).cwiseAbs().transpose().dot(half));
  }
  return z;
}

struct Face {
  double depth;
  ImVec2 corners[4];
  ImU32 fill;
  bool outline;
};

void collect_faces(const GaitPose& pose, double len, const OrbitProjection& view,
                   const SnakeViewStyle& style, float alpha, std::vector<Face>& faces) {
  const Eigen::Matrix3d vt = pose.chassis.axes.transpose();
  const Eigen::Vector3d half = module_half_extents(len);
  const Eigen::Vector3d light = (view.toward + 0.6 * view.up).normalized();
  for (std::size_t m = 0; m < pose.chain.positions.size(); ++m) {
    const Eigen::Vector3d c = vt * (pose.chain.positions[m] - pose.chassis.origin);
    const Eigen::Matrix3d a = vt * pose.chain.rotations[m];
    const ImU32 base = m == 0 ? style.head : style.module;
    for (int axis = 0; axis < 3; ++axis) {
      for (int sign : {-1, 1}) {
        const Eigen::Vector3d n = sign * a.col(axis);
        if (n.dot(view.toward) <= 0.0) {
          continue;  // faces away from the viewer
        }
        const int u = (axis + 1) % 3, w = (axis + 2) % 3;
        const Eigen::Vector3d fc = c + n * half(axis);
        Face f;
        f.depth = fc.dot(view.toward);
        const double su[4] = {-1, 1, 1, -1}, sw[4] = {-1, -1, 1, 1};
        for (int k = 0; k < 4; ++k) {
          f.corners[k] = view.project(fc + su[k] * half(u) * a.col(u) + sw[k] * half(w) * a.col(w));
        }
        f.fill = shade(base, n.dot(light), alpha);
        f.outline = alpha >= 1.0f;
        faces.push_back(f);
      }
    }
  }
}

// A robot's links: segments between consecutive points, a dot at each (the head's larger).
void draw_segments(ImDrawList* dl, const GaitPose& pose, const OrbitProjection& view,
                   const SnakeViewStyle& style, float alpha) {
  const Eigen::Matrix3d vt = pose.chassis.axes.transpose();
  std::vector<ImVec2> at;
  for (const auto& q : pose.chain.positions) {
    at.push_back(view.project(vt * (q - pose.chassis.origin)));
  }
  for (std::size_t k = 1; k < at.size(); ++k) {
    dl->AddLine(at[k - 1], at[k], shade(style.module, 1.0, alpha), 4.0f);
  }
  for (std::size_t k = 0; k < at.size(); ++k) {
    dl->AddCircleFilled(at[k], k == 0 ? 6.0f : 3.5f,
                        shade(k == 0 ? style.head : style.module, 0.8, alpha));
  }
}

void arrow(ImDrawList* dl, ImVec2 a, ImVec2 b, ImU32 color, float thickness) {
  dl->AddLine(a, b, color, thickness);
  const float dx = b.x - a.x, dy = b.y - a.y, l = std::sqrt(dx * dx + dy * dy);
  if (l < 1.0f) {
    return;
  }
  const float ux = dx / l, uy = dy / l, s = 8.0f;
  dl->AddTriangleFilled(b, ImVec2(b.x - s * ux + 0.5f * s * uy, b.y - s * uy - 0.5f * s * ux),
                        ImVec2(b.x - s * ux - 0.5f * s * uy, b.y - s * uy + 0.5f * s * ux), color);
}

// The path and the travel arrow (white), in the pose's chassis frame; the arrow 6 modules long.
void draw_travel(ImDrawList* dl, const GaitPose& pose, const SnakeViewTravel& travel, double len,
                 const OrbitProjection& view) {
  const Eigen::Matrix3d vt = pose.chassis.axes.transpose();
  std::vector<ImVec2> at;
  at.reserve(travel.path.size());
  for (const Eigen::Vector3d& p : travel.path) {
    at.push_back(view.project(vt * (p - pose.chassis.origin)));
  }
  if (at.size() > 1) {
    dl->AddPolyline(at.data(), static_cast<int>(at.size()), IM_COL32(200, 200, 210, 150),
                    ImDrawFlags_None, 1.5f);
  }
  if (travel.direction.norm() > 0.0) {
    const ImU32 white = travel.stale ? IM_COL32(240, 240, 245, 90) : IM_COL32(240, 240, 245, 255);
    const Eigen::Vector3d tip = vt * travel.direction.normalized() * 6.0 * len;
    arrow(dl, view.project(Eigen::Vector3d::Zero()), view.project(tip), white, 3.0f);
    dl->AddText(view.project(tip), white, "travel");
  }
}

}  // namespace

double mean_point_spacing_m(const GaitPose& pose) {
  const auto& p = pose.chain.positions;
  double sum = 0.0;
  for (std::size_t k = 1; k < p.size(); ++k) {
    sum += (p[k] - p[k - 1]).norm();
  }
  return p.size() > 1 ? sum / static_cast<double>(p.size() - 1) : 0.0;
}

void draw_snake_view(const char* id, ImVec2 size, const GaitPose& pose,
                     const std::vector<const GaitPose*>& ghosts, double module_length_m,
                     OrbitCamera& camera, const SnakeViewStyle& style, bool interactive,
                     const SnakeViewTravel* travel) {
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
  const double len = module_length_m;
  // Fit the farthest module (of the pose and its ghosts) from the chassis origin, plus a module.
  double radius = 0.0;
  for (const GaitPose* p : ghosts) {
    for (const auto& q : p->chain.positions) {
      radius = std::max(radius, (q - p->chassis.origin).norm());
    }
  }
  for (const auto& q : pose.chain.positions) {
    radius = std::max(radius, (q - pose.chassis.origin).norm());
  }
  const OrbitProjection view = make_projection(camera, min, size, 2.0 * (radius + len));

  // The ground grid: the chassis x-y plane, lowered to the underside of the lowest module (of
  // the pose and its ghosts) so that it never cuts the body; drawn first, under everything.
  if (style.ground_grid) {
    const Eigen::Vector3d half = module_half_extents(len);
    double z = lowest_z(pose, half);
    for (const GaitPose* g : ghosts) {
      z = std::min(z, lowest_z(*g, half));
    }
    draw_ground_grid(dl, view, GroundPlane{Eigen::Vector3d(0.0, 0.0, z)}, min, max);
  }

  if (style.links_as_segments) {
    for (const GaitPose* g : ghosts) {
      draw_segments(dl, *g, view, style, style.ghost_alpha);
    }
    draw_segments(dl, pose, view, style, 1.0f);
  }
  std::vector<Face> faces;
  for (const GaitPose* g : ghosts) {
    if (!style.links_as_segments) {
      collect_faces(*g, len, view, style, style.ghost_alpha, faces);
    }
  }
  const std::size_t ghost_faces = faces.size();
  if (!style.links_as_segments) {
    collect_faces(pose, len, view, style, 1.0f, faces);
  }
  // Ghosts first, then the pose, each back to front.
  std::sort(faces.begin(), faces.begin() + static_cast<long>(ghost_faces),
            [](const Face& a, const Face& b) { return a.depth < b.depth; });
  std::sort(faces.begin() + static_cast<long>(ghost_faces), faces.end(),
            [](const Face& a, const Face& b) { return a.depth < b.depth; });
  for (const Face& f : faces) {
    dl->AddConvexPolyFilled(f.corners, 4, f.fill);
    if (f.outline) {
      dl->AddPolyline(f.corners, 4, IM_COL32(20, 20, 24, 160), ImDrawFlags_Closed, 1.0f);
    }
  }

  if (travel) {
    draw_travel(dl, pose, *travel, len, view);
  }
  // Chassis axes at its origin (the origin of this view).
  const ImVec2 o = view.project(Eigen::Vector3d::Zero());
  const ImU32 colors[3] = {IM_COL32(230, 60, 60, 255), IM_COL32(70, 200, 80, 255),
                           IM_COL32(80, 130, 240, 255)};
  const char* names[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    const ImVec2 e = view.project(Eigen::Vector3d::Unit(k) * 3.0 * len);
    arrow(dl, o, e, colors[k], 2.5f);
    dl->AddText(ImVec2(e.x + 3, e.y - 3), colors[k], names[k]);
  }
  // The camera's view direction from the head.
  const Eigen::Matrix3d vt = pose.chassis.axes.transpose();
  const Eigen::Vector3d head = vt * (pose.chain.positions[0] - pose.chassis.origin);
  const Eigen::Vector3d dir = vt * pose.camera_dir;
  arrow(dl, view.project(head), view.project(head + dir * 5.0 * len), IM_COL32(250, 220, 60, 255),
        2.5f);
  dl->AddText(view.project(head + dir * 5.0 * len), IM_COL32(250, 220, 60, 255), "camera");
  if (style.axis_gizmo) {
    draw_axis_gizmo(dl, view, max);
  }
  dl->PopClipRect();
}

}  // namespace gaittrust::render
