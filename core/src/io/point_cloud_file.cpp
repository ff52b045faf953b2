#include <charconv>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/io/atomic_file.hpp>
#include <gaittrust/io/point_cloud_file.hpp>
#include <sstream>

#include "io/text_lines.hpp"

namespace gaittrust::io {

ColoredPoints parse_ply_ascii(std::string_view text, const std::string& source) {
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
  std::vector<std::string> properties;
  bool header_done = false;
  while (lines.next(line, n)) {
    std::string l(line);
    while (!l.empty() && (l.back() == '\r' || l.back() == ' ')) {
      l.pop_back();
    }
    std::istringstream in(l);
    std::string word;
    in >> word;
    if (word == "format") {
      std::string kind;
      in >> kind;
      if (kind != "ascii") {
        fail("expected 'format ascii 1.0' (binary PLY is not read)");
      }
    } else if (word == "element") {
      std::string what;
      in >> what >> count;
      if (what != "vertex" || count < 0) {
        fail("expected 'element vertex N'");
      }
    } else if (word == "property") {
      std::string type, name;
      in >> type >> name;
      properties.push_back(name);
    } else if (word == "end_header") {
      header_done = true;
      break;
    } else if (word != "comment" && !word.empty()) {
      fail("expected a PLY header line, got '" + word + "'");
    }
  }
  if (!header_done || count < 0) {
    fail("expected a header with 'element vertex N' and 'end_header'");
  }
  if (properties != std::vector<std::string>{"x", "y", "z", "red", "green", "blue"}) {
    fail("expected the properties x y z red green blue");
  }
  ColoredPoints out;
  out.positions.reserve(static_cast<std::size_t>(count));
  out.colors.reserve(static_cast<std::size_t>(count));
  for (long long i = 0; i < count; ++i) {
    if (!lines.next(line, n)) {
      fail("expected " + std::to_string(count) + " points");
    }
    double v[6];
    std::size_t pos = 0;
    for (double& x : v) {
      while (pos < line.size() && (line[pos] == ' ' || line[pos] == '\t')) {
        ++pos;
      }
      const auto [ptr, ec] = std::from_chars(line.data() + pos, line.data() + line.size(), x);
      if (ec != std::errc() || !std::isfinite(x)) {
        fail("expected x y z r g b numbers");
      }
      pos = static_cast<std::size_t>(ptr - line.data());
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
  return out;
}

ColoredPoints read_ply_file(const std::string& path) {
  return parse_ply_ascii(read_text_file(path), path);
}

}  // namespace gaittrust::io
