#include <gaittrust/slam/pose_graph.hpp>
#include <set>

namespace gaittrust {

GraphInfo graph_info(const PoseGraph& g) {
  GraphInfo info;
  info.dimension = g.dimension;
  std::set<long long> ids;
  for (const auto& v : g.vertices) {
    ids.insert(v.id);
  }
  for (const auto& e : g.edges) {
    ids.insert(e.from);
    ids.insert(e.to);
    if (e.to == e.from + 1) {
      ++info.sequential_edges;
    } else {
      ++info.loop_edges;
    }
  }
  info.vertices = static_cast<long long>(ids.size());
  info.edges = static_cast<long long>(g.edges.size());
  info.fixed = static_cast<long long>(g.fixed.size());
  info.ignored_tags = g.ignored_tags;
  return info;
}

}  // namespace gaittrust
