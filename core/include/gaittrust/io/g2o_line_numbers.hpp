#pragma once
// Where each element of a g2o file is, so that a check made after reading (an edge's information
// matrix, a FIX id) can name the file's line. The k-th entry belongs to the k-th edge or FIX id of
// io::parse_g2o on the same text.
#include <gaittrust/slam/graph_source_lines.hpp>
#include <string_view>

namespace gaittrust::io {

using G2oLineNumbers = gaittrust::GraphSourceLines;

G2oLineNumbers g2o_line_numbers(std::string_view text);

}  // namespace gaittrust::io
