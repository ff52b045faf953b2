#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <gaittrust/error.hpp>
#include <gaittrust/io/point_cloud_file.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <gaittrust/text/text_file.hpp>

#include "text/text_lines.hpp"
#include "text/tokens.hpp"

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

namespace {

constexpr std::string_view kBom = "\xEF\xBB\xBF";

// A binary PLY's header: the vertex count, each coordinate's size (4 float, 8 double), the byte
// order, and where the data start.
struct BinaryHeader {
  long long count = -1;
  std::size_t count_line = 0;
  int coordinate_bytes[3] = {0, 0, 0};
  bool little_endian = true;
  std::size_t data_offset = 0;
  std::size_t row_bytes() const {
    return static_cast<std::size_t>(coordinate_bytes[0] + coordinate_bytes[1] +
                                    coordinate_bytes[2]) +
           3;
  }
};

// The end of the header ("end_header" and its line end), or npos.
std::size_t header_end(std::string_view bytes) {
  for (std::size_t at = bytes.find("end_header"); at != std::string_view::npos;
       at = bytes.find("end_header", at + 1)) {
    const bool line_start = at == 0 || bytes[at - 1] == '\n';
    std::size_t end = at + 10;
    if (end < bytes.size() && bytes[end] == '\r') {
      ++end;
    }
    if (line_start && end < bytes.size() && bytes[end] == '\n') {
      return end + 1;
    }
  }
  return std::string_view::npos;
}

std::string_view format_of(std::string_view bytes) {
  const auto at = bytes.find("\nformat ");
  if (at == std::string_view::npos) {
    return {};
  }
  const auto end = bytes.find_first_of(" \r\n", at + 8);
  return bytes.substr(at + 8, end == std::string_view::npos ? end : end - at - 8);
}

BinaryHeader parse_binary_header(std::string_view bytes, const std::string& source) {
  const std::size_t end = header_end(bytes);
  detail::TextLines lines(bytes.substr(0, end == std::string_view::npos ? bytes.size() : end));
  std::string_view line;
  std::size_t n = 0;
  auto fail = [&](const std::string& expected) -> void {
    throw InputError(source, "line " + std::to_string(n), expected);
  };
  if (!lines.next(line, n) || detail::trim(line) != "ply") {
    fail("expected 'ply'");
  }
  BinaryHeader h;
  std::vector<std::string> vertex_props;
  enum { none, vertex, face } element = none;
  bool face_seen = false, done = false;
  while (lines.next(line, n)) {
    const auto f = detail::split_fields(line, detail::Separators::white_space);
    const std::string_view word = f.empty() ? std::string_view() : f[0];
    auto field = [&f](std::size_t i) { return i < f.size() ? f[i] : std::string_view(); };
    if (word == "format") {
      if ((field(1) != "binary_little_endian" && field(1) != "binary_big_endian") ||
          field(2) != "1.0" || f.size() != 3) {
        fail("expected 'format binary_little_endian 1.0' or 'format binary_big_endian 1.0'");
      }
      h.little_endian = field(1) == "binary_little_endian";
    } else if (word == "element" && field(1) == "vertex" && element == none) {
      if (f.size() != 3 || !detail::parse_integer(field(2), h.count) || h.count < 0) {
        fail("expected 'element vertex N'");
      }
      h.count_line = n;
      element = vertex;
    } else if (word == "element" && field(1) == "face" && element == vertex && !face_seen) {
      long long faces = -1;
      if (f.size() != 3 || !detail::parse_integer(field(2), faces) || faces != 0) {
        fail("expected 'element face 0' (a point cloud has no faces)");
      }
      element = face;
      face_seen = true;
    } else if (word == "property" && element == vertex) {
      const std::string_view type = field(1), name = field(2);
      const bool coordinate = name == "x" || name == "y" || name == "z";
      const int bytes_of_type = type == "float" || type == "float32"    ? 4
                                : type == "double" || type == "float64" ? 8
                                : type == "uchar" || type == "uint8"    ? 1
                                                                        : 0;
      if (f.size() != 3 || bytes_of_type == 0 || (coordinate && bytes_of_type == 1) ||
          (!coordinate && bytes_of_type != 1)) {
        fail("expected 'property float|double x|y|z' or 'property uchar red|green|blue'");
      }
      if (coordinate && vertex_props.size() < 3) {
        h.coordinate_bytes[vertex_props.size()] = bytes_of_type;
      }
      vertex_props.emplace_back(name);
    } else if (word == "property" && element == face) {
      if (f.size() != 5 || field(1) != "list" || field(4) != "vertex_indices") {
        fail("expected 'property list uchar int vertex_indices'");
      }
    } else if (word == "end_header") {
      done = true;
      break;
    } else if (word != "comment" && word != "obj_info" && !word.empty()) {
      fail("expected a PLY header line, got '" + std::string(word) + "'");
    }
  }
  if (!done || h.count < 0) {
    fail("expected a header with 'element vertex N' and 'end_header'");
  }
  if (vertex_props != std::vector<std::string>{"x", "y", "z", "red", "green", "blue"}) {
    fail("expected the properties x y z red green blue");
  }
  h.data_offset = end;
  return h;
}

double read_coordinate(const char* p, int bytes, bool little_endian) {
  unsigned char b[8];
  for (int i = 0; i < bytes; ++i) {
    b[i] = static_cast<unsigned char>(p[little_endian ? i : bytes - 1 - i]);
  }
  std::uint64_t bits = 0;
  for (int i = bytes - 1; i >= 0; --i) {
    bits = (bits << 8) | b[i];
  }
  if (bytes == 4) {
    const auto u = static_cast<std::uint32_t>(bits);
    float f = 0;
    std::memcpy(&f, &u, sizeof f);
    return f;
  }
  double d = 0;
  std::memcpy(&d, &bits, sizeof d);
  return d;
}

ColoredPoints parse_ply_binary(std::string_view bytes, const std::string& source) {
  const BinaryHeader h = parse_binary_header(bytes, source);
  const std::size_t row = h.row_bytes();
  const std::size_t remaining = bytes.size() - h.data_offset;
  // Checked before anything is reserved: a header may claim 10^12 points.
  if (static_cast<unsigned long long>(h.count) > remaining / row) {
    throw InputError(source, "line " + std::to_string(h.count_line),
                     "expected at most " + std::to_string(remaining / row) + " points in the " +
                         std::to_string(remaining) + " bytes after the header (" +
                         std::to_string(row) + " a point), got 'element vertex " +
                         std::to_string(h.count) + "'");
  }
  const auto count = static_cast<std::size_t>(h.count);
  if (remaining != count * row) {
    throw InputError(source, "byte " + std::to_string(h.data_offset + count * row),
                     "expected the end of the file after " + std::to_string(count) +
                         " points (as 'element vertex' declares), got " +
                         std::to_string(remaining - count * row) + " more bytes");
  }
  ColoredPoints out;
  out.positions.reserve(count);
  out.colors.reserve(count);
  const char* p = bytes.data() + h.data_offset;
  for (std::size_t i = 0; i < count; ++i) {
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) {
      v[k] = read_coordinate(p, h.coordinate_bytes[k], h.little_endian);
      if (!std::isfinite(v[k])) {
        throw InputError(
            source,
            "point " + std::to_string(i) + " (byte " + std::to_string(p - bytes.data()) + ")",
            "expected finite coordinates");
      }
      p += h.coordinate_bytes[k];
    }
    out.positions.push_back(v);
    out.colors.push_back({static_cast<unsigned char>(p[0]), static_cast<unsigned char>(p[1]),
                          static_cast<unsigned char>(p[2])});
    p += 3;
  }
  return out;
}

}  // namespace

ColoredPoints parse_ply(std::string_view bytes, const std::string& source) {
  if (bytes.substr(0, kBom.size()) == kBom) {
    bytes.remove_prefix(kBom.size());
  }
  const std::size_t end = header_end(bytes);
  const std::string_view format =
      format_of(bytes.substr(0, end == std::string_view::npos ? bytes.size() : end));
  if (format == "binary_little_endian" || format == "binary_big_endian") {
    return parse_ply_binary(bytes, source);
  }
  return parse_ply_ascii(bytes, source);
}

ColoredPoints read_ply_file(const std::string& path) {
  // Bounded as it arrives: a binary file's header tells its size (a longer file, or /dev/zero
  // after a header, ends once past it); an ASCII file is text (a NUL byte ends it); no header in
  // the first MiB ends it too.
  constexpr std::size_t kMaxHeaderBytes = std::size_t{1} << 20;
  std::size_t limit = kDataMaxBytes, checked = 0;
  enum { unknown, ascii, binary } kind = unknown;
  const std::string bytes = read_binary_file(path, kDataMaxBytes, [&](std::string_view all) {
    if (kind == unknown) {
      const std::size_t end = header_end(all.substr(0, std::min(all.size(), kMaxHeaderBytes)));
      if (end == std::string_view::npos) {
        if (all.size() >= kMaxHeaderBytes) {
          checked_text(all.substr(0, kMaxHeaderBytes), path);
          throw InputError(path, "",
                           "expected a PLY header ending in 'end_header' in its first MiB");
        }
        return limit;
      }
      const auto format = format_of(all.substr(0, end));
      kind = format == "binary_little_endian" || format == "binary_big_endian" ? binary : ascii;
      if (kind == binary) {
        const BinaryHeader h = parse_binary_header(all.substr(0, end), path);
        if (static_cast<unsigned long long>(h.count) <= (kDataMaxBytes - end) / h.row_bytes()) {
          limit = end + static_cast<std::size_t>(h.count) * h.row_bytes();
        }
      }
    }
    if (kind == ascii && all.find('\0', checked) != std::string_view::npos) {
      checked_text(all, path);  // throws naming the line
    }
    checked = all.size();
    return limit;
  });
  return parse_ply(bytes, path);
}

}  // namespace gaittrust::io
