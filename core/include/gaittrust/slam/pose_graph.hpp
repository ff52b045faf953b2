#pragma once
// A g2o pose graph (formats.md): 3D (VERTEX_SE3:QUAT, EDGE_SE3:QUAT with 21 upper-triangular
// information entries) or 2D (VERTEX_SE2, EDGE_SE2 with 6), FIX lines, and any other line kept
// verbatim (its tag counted as ignored), all in file order so that a rewrite keeps the file's
// shape.
#include <map>
#include <string>
#include <vector>

namespace gaittrust {

struct GraphVertex {
  long long id = 0;
  std::vector<double> estimate;  // 3D: x y z qx qy qz qw; 2D: x y theta
};

struct GraphEdge {
  long long from = 0, to = 0;
  std::vector<double> measurement;  // as the vertex estimate
  std::vector<double> information;  // upper triangle, row by row: 21 (3D) or 6 (2D) entries
};

struct PoseGraph {
  int dimension = 0;  // 2 or 3; 0 while empty
  std::vector<GraphVertex> vertices;
  std::vector<GraphEdge> edges;
  std::vector<long long> fixed;
  std::vector<std::string> other_lines;  // lines with other tags, verbatim
  std::map<std::string, long long> ignored_tags;
  // File order: which list each line went to ('v', 'e', 'f', 'o') and its index there.
  std::vector<std::pair<char, std::size_t>> order;
};

struct GraphInfo {
  int dimension = 0;
  long long vertices = 0, edges = 0, sequential_edges = 0, loop_edges = 0, fixed = 0;
  std::map<std::string, long long> ignored_tags;
};

// Vertices named only by edges count too; sequential edges go from vertex i to i + 1.
GraphInfo graph_info(const PoseGraph& graph);

}  // namespace gaittrust
