#include <algorithm>
#include <gaittrust/error.hpp>
#include <gaittrust/io/atomic_file.hpp>
#include <gaittrust/io/point_cloud_file.hpp>
#include <gaittrust/io/text_file.hpp>

#include "io/text_lines.hpp"
#include "io/tokens.hpp"

namespace gaittrust::io {

ColoredPoints parse_ply_ascii(std::string_view text, const std::string& source) {
  text = checked_text(text, source);
  detail::TextLines lines(text);
  std::string_view line;
  std::size_t n = 0;
  auto fail = [&](const std::string& expected) -> void {
    throw InputError(source, "line " + std::to_string(n), expected);
  };
  if (!lines.next(line, n) || line.substr(0, 3) != "ply") {
    fail("expected 'ply'");
  }
  long long count = -1;
  std::size_t count_line = 0;
  std::vector<std::string> properties;
  bool header_done = false;
  while (lines.next(line, n)) {
    const auto f = detail::split_fields(line, detail::Separators::white_space);
    const std::string_view word = f.empty() ? std::string_view() : f[0];
    auto field = [&f](std::size_t i) { return i < f.size() ? f[i] : std::string_view(); };
    if (word == "format") {
      if (field(1) != "ascii") {
        fail("expected 'format ascii 1.0' (binary PLY is not read)");
      }
    } else if (word == "element") {
      if (field(1) != "vertex" || !detail::parse_integer(field(2), count) || count < 0) {
        fail("expected 'element vertex N'");
      }
      count_line = n;
    } else if (word == "property") {
      properties.emplace_back(field(2));
    } else if (word == "end_header") {
      header_done = true;
      break;
    } else if (word != "comment" && !word.empty()) {
      fail("expected a PLY header line, got '" + std::string(word) + "'");
    }
  }
  if (!header_done || count < 0) {
    fail("expected a header with 'element vertex N' and 'end_header'");
  }
  if (properties != std::vector<std::string>{"x", "y", "z", "red", "green", "blue"}) {
    fail("expected the properties x y z red green blue");
  }
  // The shortest point row is "0 0 0 0 0 0\n": a count the remaining bytes cannot hold is an
  // error here, before anything is reserved (a header may claim 10^12 points).
  constexpr std::size_t kMinRowBytes = 12;
  const std::size_t remaining = text.size() - std::min(text.size(), lines.offset());
  if (static_cast<unsigned long long>(count) > remaining / kMinRowBytes + 1) {
    throw InputError(source, "line " + std::to_string(count_line),
                     "expected at most " + std::to_string(remaining / kMinRowBytes + 1) +
                         " points in the " + std::to_string(remaining) +
                         " bytes after the header, got 'element vertex " + std::to_string(count) +
                         "'");
  }
  ColoredPoints out;
  std::vector<std::string_view> fields;
  out.positions.reserve(static_cast<std::size_t>(count));
  out.colors.reserve(static_cast<std::size_t>(count));
  for (long long i = 0; i < count; ++i) {
    if (!lines.next(line, n)) {
      fail("expected " + std::to_string(count) + " points");
    }
    detail::split_fields(line, fields, detail::Separators::white_space);
    if (fields.size() != 6) {
      fail("expected x y z r g b numbers (the 6 declared properties), got " +
           std::to_string(fields.size()) + " fields");
    }
    double v[6] = {};
    for (std::size_t k = 0; k < 6; ++k) {
      if (!detail::parse_finite(fields[k], v[k])) {
        fail("expected x y z r g b numbers");
      }
    }
    for (int c = 3; c < 6; ++c) {
      if (v[c] < 0 || v[c] > 255) {
        fail("expected colours 0..255");
      }
    }
    out.positions.emplace_back(v[0], v[1], v[2]);
    out.colors.push_back({static_cast<unsigned char>(v[3]), static_cast<unsigned char>(v[4]),
                          static_cast<unsigned char>(v[5])});
  }
  // Read to the end: only blank lines may follow the declared points.
  while (lines.next(line, n)) {
    if (!detail::trim(line).empty()) {
      fail("expected the end of the file after " + std::to_string(count) +
           " points (as 'element vertex' declares), got more");
    }
  }
  return out;
}

ColoredPoints read_ply_file(const std::string& path) {
  return parse_ply_ascii(read_text_file(path), path);
}

}  // namespace gaittrust::io
