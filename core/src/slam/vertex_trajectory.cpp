#include <algorithm>
#include <gaittrust/slam/graph_algebra.hpp>
#include <gaittrust/slam/vertex_trajectory.hpp>

namespace gaittrust {

Trajectory vertex_trajectory(const PoseGraph& g, const VertexStamps& stamps) {
  Trajectory t;
  t.poses.reserve(g.vertices.size());
  for (const auto& v : g.vertices) {
    const double t_s = stamps.empty() ? static_cast<double>(v.id) : stamps.at(v.id);
    t.poses.push_back(stamped_pose(t_s, pose_of(v.estimate, g.dimension)));
  }
  std::stable_sort(t.poses.begin(), t.poses.end(), [](const StampedPose& a, const StampedPose& b) {
    return a.timestamp_s < b.timestamp_s;
  });
  return t;
}

}  // namespace gaittrust
