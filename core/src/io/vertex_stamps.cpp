#include <algorithm>
#include <charconv>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/io/atomic_file.hpp>
#include <gaittrust/io/vertex_stamps.hpp>
#include <gaittrust/slam/graph_algebra.hpp>
#include <stdexcept>
#include <vector>

#include "io/text_lines.hpp"

namespace gaittrust::io {

namespace {

std::vector<std::string_view> fields_of(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  auto sep = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == ','; };
  while (i < line.size()) {
    while (i < line.size() && sep(line[i])) {
      ++i;
    }
    std::size_t j = i;
    while (j < line.size() && !sep(line[j])) {
      ++j;
    }
    if (j > i) {
      out.push_back(line.substr(i, j - i));
    }
    i = j;
  }
  return out;
}

template <typename T>
bool parse_number(std::string_view s, T& v) {
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && ptr == s.data() + s.size();
}

}  // namespace

VertexStamps parse_vertex_stamps(std::string_view text, const std::string& source,
                                 const std::vector<long long>& ids_in_order) {
  VertexStamps out;
  detail::TextLines lines(text);
  std::string_view line;
  std::size_t line_no = 0, rows = 0, last_line = 1;
  bool tum = false, first = true;
  while (lines.next(line, line_no)) {
    const auto f = fields_of(line);
    if (f.empty() || f[0][0] == '#') {
      continue;
    }
    const std::string where = "line " + std::to_string(line_no);
    last_line = line_no;
    double t = 0.0;
    if (first) {
      first = false;
      if (!parse_number(f[0], t)) {
        continue;  // a header such as `id,timestamp_s`
      }
      tum = f.size() == 8;
    }
    if (tum) {
      if (f.size() != 8 || !parse_number(f[0], t) || !std::isfinite(t)) {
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
      if (f.size() != 2 || !parse_number(f[0], id) || !parse_number(f[1], t) || !std::isfinite(t)) {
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

bool looks_like_g2o(std::string_view text) {
  detail::TextLines lines(text);
  std::string_view line;
  std::size_t n = 0;
  while (lines.next(line, n)) {
    const auto f = fields_of(line);
    if (f.empty()) {
      continue;
    }
    if (f[0][0] == '#') {
      continue;
    }
    return f[0].rfind("VERTEX", 0) == 0 || f[0].rfind("EDGE", 0) == 0 || f[0] == "FIX";
  }
  return false;
}

}  // namespace gaittrust::io
