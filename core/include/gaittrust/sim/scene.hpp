#pragma once
// A lab-like scene for the simulated Kinect experiment (assets/scenes/*.json, format
// `gaittrust.scene/1`, docs/formats.md): a textured floor (z = 0), a textured wall ahead of the
// robot (the plane x = wall.x_m, facing -x), and upright cylinders (pipes) standing on the floor.
// Everything is analytic, so the true distance of a point to the scene's surfaces is exact (the
// map error of the experiment).
#include <Eigen/Core>
#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace gaittrust {

struct SceneTexture {
  unsigned seed = 1;
  double pixels_per_m = 300.0;  // resolution of the texture image, which covers the whole surface
  std::array<unsigned char, 3> base{180, 170, 150};
};

struct SceneCylinder {
  double x_m = 0, y_m = 0, radius_m = 0.05, height_m = 1.0;
  std::array<unsigned char, 3> color{60, 60, 60};
};

struct Scene {
  std::string name = "lab";
  double floor_x_min_m = -1.0, floor_x_max_m = 4.0, floor_y_min_m = -3.0, floor_y_max_m = 3.0;
  SceneTexture floor_texture{3, 200.0, {150, 140, 120}};
  double wall_x_m = 3.0, wall_y_min_m = -3.0, wall_y_max_m = 3.0, wall_height_m = 2.0;
  SceneTexture wall_texture{1, 300.0, {200, 200, 190}};
  std::vector<SceneCylinder> cylinders;

  // The distance from p to the nearest surface: the floor rectangle, the wall rectangle, the
  // cylinders' sides and tops.
  double distance_to_surface_m(const Eigen::Vector3d& p) const;
};

// The built-in lab scene (the same as assets/scenes/lab.scene.json).
Scene default_scene();

}  // namespace gaittrust
