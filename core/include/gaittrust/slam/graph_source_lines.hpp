#pragma once
// Where a pose graph's edges and FIX ids stand in the file it was read from, so that a check made
// after reading (the optimiser's information matrices, its FIX ids) can name the file's line. The
// k-th entry belongs to the k-th edge or FIX id; io::g2o_line_numbers fills it from g2o text.
#include <cstddef>
#include <vector>

namespace gaittrust {

struct GraphSourceLines {
  std::vector<std::size_t> edges;  // 1-based line of each EDGE_SE2 / EDGE_SE3:QUAT line
  std::vector<std::size_t> fixed;  // 1-based line of each id on a FIX line
};

}  // namespace gaittrust
