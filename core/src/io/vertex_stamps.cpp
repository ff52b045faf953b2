#include <algorithm>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/io/atomic_file.hpp>
#include <gaittrust/io/vertex_stamps.hpp>
#include <gaittrust/slam/graph_algebra.hpp>
#include <stdexcept>
#include <vector>

#include "io/text_lines.hpp"
#include "io/tokens.hpp"

namespace gaittrust::io {

VertexStamps parse_vertex_stamps(std::string_view text, const std::string& source,
                                 const std::vector<long long>& ids_in_order) {
  VertexStamps out;
  detail::TextLines lines(text);
  std::string_view line;
  std::size_t line_no = 0, rows = 0, last_line = 1;
  bool tum = false, first = true;
  while (lines.next(line, line_no)) {
    const auto f = detail::split_fields(line);
    if (f.empty() || f[0][0] == '#') {
      continue;
    }
    const std::string where = "line " + std::to_string(line_no);
    last_line = line_no;
    double t = 0.0;
    if (first) {
      first = false;
      if (!detail::parse_number(f[0], t)) {
        continue;  // a header such as `id,timestamp_s`
      }
      tum = f.size() == 8;
    }
    if (tum) {
      if (f.size() != 8 || !detail::parse_finite(f[0], t)) {
        throw InputError(source, where, "expected a TUM row: timestamp tx ty tz qx qy qz qw");
      }
      if (rows >= ids_in_order.size()) {
        throw InputError(
            source, where,
            "expected one row per vertex (" + std::to_string(ids_in_order.size()) + "), got more");
      }
      out[ids_in_order[rows]] = t;
    } else {
      long long id = 0;
      if (f.size() != 2 || !detail::parse_integer(f[0], id) || !detail::parse_finite(f[1], t)) {
        throw InputError(source, where, "expected 'id timestamp_s' (a whole number, a number)");
      }
      if (!out.emplace(id, t).second) {
        throw InputError(source, where, "expected each vertex id once, got " + std::to_string(id));
      }
    }
    ++rows;
  }
  if (rows == 0) {
    throw InputError(source, "line 1", "expected vertex time stamps, got none");
  }
  if (tum && rows != ids_in_order.size()) {
    throw InputError(source, "line " + std::to_string(last_line),
                     "expected one row per vertex (" + std::to_string(ids_in_order.size()) +
                         "), got " + std::to_string(rows));
  }
  return out;
}

VertexStamps read_vertex_stamps(const std::string& path, const std::vector<long long>& ids) {
  return parse_vertex_stamps(read_text_file(path), path, ids);
}

}  // namespace gaittrust::io
