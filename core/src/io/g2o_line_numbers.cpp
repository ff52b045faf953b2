#include <gaittrust/io/g2o_line_numbers.hpp>

#include "text/text_lines.hpp"

namespace gaittrust::io {

namespace {

bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r';
}

}  // namespace

G2oLineNumbers g2o_line_numbers(std::string_view text) {
  G2oLineNumbers out;
  detail::TextLines lines(text);
  std::string_view line;
  std::size_t line_no = 0;
  while (lines.next(line, line_no)) {
    std::size_t i = 0;
    while (i < line.size() && is_blank(line[i])) {
      ++i;
    }
    std::size_t j = i;
    while (j < line.size() && !is_blank(line[j])) {
      ++j;
    }
    const std::string_view tag = line.substr(i, j - i);
    if (tag == "EDGE_SE2" || tag == "EDGE_SE3:QUAT") {
      out.edges.push_back(line_no);
    } else if (tag == "FIX") {
      // One entry per id, as the reader appends one fixed id per token.
      for (std::size_t k = j; k < line.size();) {
        while (k < line.size() && is_blank(line[k])) {
          ++k;
        }
        if (k == line.size()) {
          break;
        }
        out.fixed.push_back(line_no);
        while (k < line.size() && !is_blank(line[k])) {
          ++k;
        }
      }
    }
  }
  return out;
}

}  // namespace gaittrust::io
