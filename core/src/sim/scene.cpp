#include <algorithm>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/sim/scene.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <limits>

#include "text/json_reader.hpp"

namespace gaittrust {

namespace {

// Distance from p to the axis-aligned rectangle {fixed coordinate = c, a in [a0, a1], b in
// [b0, b1]} given p's (a, b, fixed) coordinates.
double rectangle_distance(double a, double b, double off, double a0, double a1, double b0,
                          double b1) {
  const double da = std::max({a0 - a, 0.0, a - a1});
  const double db = std::max({b0 - b, 0.0, b - b1});
  return std::sqrt(da * da + db * db + off * off);
}

}  // namespace

double Scene::distance_to_surface_m(const Eigen::Vector3d& p) const {
  double d = rectangle_distance(p.x(), p.y(), p.z(), floor_x_min_m, floor_x_max_m, floor_y_min_m,
                                floor_y_max_m);
  d = std::min(d, rectangle_distance(p.y(), p.z(), p.x() - wall_x_m, wall_y_min_m, wall_y_max_m,
                                     0.0, wall_height_m));
  for (const auto& c : cylinders) {
    const double r = std::hypot(p.x() - c.x_m, p.y() - c.y_m);
    // Side: radial distance to the mantle, clamped to its height; top: the disc at z = height.
    const double dz_side = std::max({0.0 - p.z(), 0.0, p.z() - c.height_m});
    const double side = std::hypot(r - c.radius_m, dz_side);
    const double dr_top = std::max(0.0, r - c.radius_m);
    const double top = std::hypot(dr_top, p.z() - c.height_m);
    d = std::min({d, side, top});
  }
  return d;
}

Scene default_scene() {
  Scene s;
  // Pipes standing in front of the wall, as in the paper's lab (a PVC pipe apparatus).
  s.cylinders = {{2.2, -0.45, 0.08, 1.1, {30, 30, 30}},
                 {2.4, 0.15, 0.06, 0.9, {200, 60, 40}},
                 {2.1, 0.6, 0.1, 1.3, {40, 80, 170}},
                 {2.6, -1.1, 0.07, 0.8, {230, 200, 60}},
                 {2.5, 1.2, 0.05, 1.0, {60, 160, 70}}};
  return s;
}

}  // namespace gaittrust
