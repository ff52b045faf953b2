#include <algorithm>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/io/vertex_stamps.hpp>
#include <gaittrust/slam/graph_algebra.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <gaittrust/text/text_file.hpp>
#include <stdexcept>
#include <vector>

#include "text/text_lines.hpp"
#include "text/tokens.hpp"

namespace gaittrust::io {

VertexStamps parse_vertex_stamps(std::string_view text, const std::string& source,
                                 const std::vector<long long>& ids_in_order, bool other_ids) {
  text = checked_text(text, source);
  VertexStamps out;
  detail::TextLines lines(text);
  std::string_view line;
  std::size_t line_no = 0, rows = 0, last_line = 1;
  // tum: a TUM trajectory; single: one time per row (KITTI's times.txt). Both are ordered: the
  // k-th row is the time of the k-th id.
  bool tum = false, single = false, first = true;
  std::vector<long long> known;  // the ids, sorted, for the 'id timestamp_s' form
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
      tum = f.size() == 8;
      single = f.size() == 1;
      if (!detail::parse_number(f[0], t)) {
        // A header names the columns of one of the two forms, in words: anything else is not a
        // header but a broken first row.
        const bool words = std::none_of(f.begin(), f.end(), [](std::string_view w) {
          double unused = 0.0;
          return detail::parse_number(w, unused);
        });
        if (!words || (f.size() != 1 && f.size() != 2 && f.size() != 8)) {
          throw InputError(source, where,
                           "expected 'id timestamp_s' rows, one time per row or a TUM trajectory "
                           "(an optional header line names 1, 2 or 8 columns in words)");
        }
        continue;
      }
    }
    const bool ordered = tum || single;
    if (single) {
      if (f.size() != 1 || !detail::parse_finite(f[0], t)) {
        throw InputError(source, where, "expected one time stamp per row (a number)");
      }
      if (rows >= ids_in_order.size()) {
        throw InputError(
            source, where,
            "expected one row per pose (" + std::to_string(ids_in_order.size()) + "), got more");
      }
    } else if (tum) {
      // Every token of a TUM row is a finite number, though only the time stamp is used.
      const bool numbers = f.size() == 8 && std::all_of(f.begin() + 1, f.end(), [](auto w) {
                             double unused = 0.0;
                             return detail::parse_finite(w, unused);
                           });
      if (!numbers || !detail::parse_finite(f[0], t)) {
        throw InputError(source, where,
                         "expected a TUM row: timestamp tx ty tz qx qy qz qw (8 finite numbers)");
      }
      if (rows >= ids_in_order.size()) {
        throw InputError(source, where,
                         "expected one row per vertex or pose (" +
                             std::to_string(ids_in_order.size()) + "), got more");
      }
    } else {
      long long id = 0;
      if (f.size() != 2 || !detail::parse_integer(f[0], id) || !detail::parse_finite(f[1], t)) {
        throw InputError(source, where, "expected 'id timestamp_s' (a whole number, a number)");
      }
      if (known.empty()) {
        known = ids_in_order;
        std::sort(known.begin(), known.end());
      }
      if (!other_ids && !std::binary_search(known.begin(), known.end(), id)) {
        throw InputError(source, where,
                         "expected the id of a vertex of the graph, got " + std::to_string(id) +
                             ", which it has no vertex of");
      }
      if (!out.emplace(id, t).second) {
        throw InputError(source, where, "expected each vertex id once, got " + std::to_string(id));
      }
    }
    const std::string_view stamp = ordered ? f[0] : f[1];
    if (!detail::parse_timestamp_s(stamp, t)) {
      throw InputError(
          source, where,
          "expected a time stamp within -1e12 .. 1e12 s, got '" + std::string(stamp) + "'");
    }
    if (ordered) {
      out[ids_in_order[rows]] = t;
    }
    ++rows;
  }
  if (rows == 0) {
    throw InputError(source, "line 1", "expected vertex time stamps, got none");
  }
  if ((tum || single) && rows != ids_in_order.size()) {
    throw InputError(source, "line " + std::to_string(last_line),
                     "expected one row per vertex or pose (" + std::to_string(ids_in_order.size()) +
                         "), got " + std::to_string(rows));
  }
  return out;
}

VertexStamps read_vertex_stamps(const std::string& path, const std::vector<long long>& ids,
                                bool other_ids) {
  return parse_vertex_stamps(read_text_file(path), path, ids, other_ids);
}

}  // namespace gaittrust::io
