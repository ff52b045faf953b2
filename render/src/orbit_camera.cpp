#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <gaittrust/render/orbit_camera.hpp>
#include <numbers>

namespace gaittrust::render {

OrbitProjection make_projection(const OrbitCamera& cam, ImVec2 min, ImVec2 size, double extent_m) {
  const double d2r = std::numbers::pi / 180.0;
  const double y = cam.yaw_deg * d2r, p = cam.pitch_deg * d2r;
  OrbitProjection v;
  v.toward = Eigen::Vector3d(std::cos(p) * std::cos(y), std::cos(p) * std::sin(y), std::sin(p));
  v.right = Eigen::Vector3d(-std::sin(y), std::cos(y), 0.0);
  v.up = v.toward.cross(v.right);
  v.centre = ImVec2(static_cast<float>(min.x + size.x / 2 + cam.pan_x),
                    static_cast<float>(min.y + size.y / 2 + cam.pan_y));
  v.scale = 0.85 * std::min(size.x, size.y) / std::max(extent_m, 1e-9) * cam.zoom;
  return v;
}

void zoom_about(OrbitCamera& camera, ImVec2 view_centre, ImVec2 pointer, double notches) {
  const double zoom = std::clamp(camera.zoom * std::pow(1.15, notches), 0.05, 50.0);
  const double f = zoom / camera.zoom;
  // A point q shows at centre + pan + scale * q; with the scale times f, the pan that keeps the
  // pointer's point in place is (pointer - centre) (1 - f) + f pan.
  camera.pan_x = (pointer.x - view_centre.x) * (1.0 - f) + f * camera.pan_x;
  camera.pan_y = (pointer.y - view_centre.y) * (1.0 - f) + f * camera.pan_y;
  camera.zoom = zoom;
}

void handle_orbit_input(OrbitCamera& camera) {
  const ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsItemActive()) {
    if (ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      camera.yaw_deg -= io.MouseDelta.x * 0.4;
      camera.pitch_deg = std::clamp(camera.pitch_deg + io.MouseDelta.y * 0.4, -90.0, 90.0);
    } else if (ImGui::IsMouseDown(ImGuiMouseButton_Right)) {
      camera.pan_x += io.MouseDelta.x;
      camera.pan_y += io.MouseDelta.y;
    }
  }
  if (ImGui::IsItemHovered() && io.MouseWheel != 0.0f) {
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    zoom_about(camera, ImVec2(0.5f * (lo.x + hi.x), 0.5f * (lo.y + hi.y)), io.MousePos,
               io.MouseWheel);
  }
}

}  // namespace gaittrust::render
