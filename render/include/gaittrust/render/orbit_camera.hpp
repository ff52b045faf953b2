#pragma once
// The orthographic orbit camera shared by the 3D views (snake, pose graph): yaw and pitch around
// the scene's centre, zoom, pan in pixels, and the projection of world points onto the screen.
#include <imgui.h>

#include <Eigen/Core>

namespace gaittrust::render {

struct OrbitCamera {
  double yaw_deg = -60.0;
  double pitch_deg = 30.0;
  double zoom = 1.0;
  double pan_x = 0.0, pan_y = 0.0;  // pixels
  void top() { *this = OrbitCamera{-90.0, 90.0, zoom, 0, 0}; }
  void side() { *this = OrbitCamera{-90.0, 0.0, zoom, 0, 0}; }
  void front() { *this = OrbitCamera{0.0, 0.0, zoom, 0, 0}; }
};

// Where the camera looks from (toward: from the scene to the viewer) and the screen mapping.
struct OrbitProjection {
  Eigen::Vector3d right, up, toward;
  ImVec2 centre;
  double scale = 1.0;  // pixels per metre
  ImVec2 project(const Eigen::Vector3d& p) const {
    return ImVec2(static_cast<float>(centre.x + scale * p.dot(right)),
                  static_cast<float>(centre.y - scale * p.dot(up)));
  }
};

// A scene of `extent_m` across, centred at the origin, fitted into the region [min, min + size].
OrbitProjection make_projection(const OrbitCamera& camera, ImVec2 min, ImVec2 size,
                                double extent_m);

// Zooms by 1.15 a wheel notch (`notches` > 0 zooms in; zoom kept in [0.05, 50]) about `pointer`:
// the point under it stays where it is, as the deviation plot zooms. `view_centre` is the centre
// of the region the projection fits the scene into (make_projection's min + size / 2).
void zoom_about(OrbitCamera& camera, ImVec2 view_centre, ImVec2 pointer, double notches);

// With the last item hovered/active: left drag orbits, right drag pans, the wheel zooms about the
// pointer (the item is the view's region).
void handle_orbit_input(OrbitCamera& camera);

}  // namespace gaittrust::render
