#pragma once
// Where each element of a g2o file is, so that a check made after reading (an edge's information
// matrix, a FIX id) can name the file's line. The k-th entry belongs to the k-th edge or FIX id of
// io::parse_g2o on the same text.
#include <cstddef>
#include <string_view>
#include <vector>

namespace gaittrust::io {

struct G2oLineNumbers {
  std::vector<std::size_t> edges;  // 1-based line of each EDGE_SE2 / EDGE_SE3:QUAT line
  std::vector<std::size_t> fixed;  // 1-based line of each id on a FIX line
};

G2oLineNumbers g2o_line_numbers(std::string_view text);

}  // namespace gaittrust::io
