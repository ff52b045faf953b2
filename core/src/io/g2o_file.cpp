#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/io/g2o_file.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <gaittrust/text/number_format.hpp>
#include <gaittrust/text/text_file.hpp>
#include <set>

#include "text/text_lines.hpp"
#include "text/tokens.hpp"

namespace gaittrust::io {

namespace {

struct LineReader {
  const std::string& source;
  std::size_t line_no;
  [[noreturn]] void fail(const std::string& expected) const {
    throw InputError(source, "line " + std::to_string(line_no), expected);
  }
  double number(std::string_view t) const {
    double v = 0.0;
    if (!detail::parse_finite(t, v)) {
      fail("expected a finite number, got '" + std::string(t) + "'");
    }
    return v;
  }
  long long id(std::string_view t) const {
    long long v = 0;
    if (!detail::parse_integer(t, v) || v < 0) {
      fail("expected a vertex id (a whole number >= 0), got '" + std::string(t) + "'");
    }
    return v;
  }
  std::vector<double> numbers(const std::vector<std::string_view>& t, std::size_t from) const {
    std::vector<double> out;
    for (std::size_t i = from; i < t.size(); ++i) {
      out.push_back(number(t[i]));
    }
    return out;
  }
  void unit_quaternion(std::vector<double>& v, std::size_t at) const {
    const double n = std::sqrt(v[at] * v[at] + v[at + 1] * v[at + 1] + v[at + 2] * v[at + 2] +
                               v[at + 3] * v[at + 3]);
    // Negated so that a norm that overflows (or is not a number) is refused too.
    if (!(n >= 1e-12 && std::isfinite(n))) {
      fail("expected a non-zero quaternion of finite length");
    }
  }
};

}  // namespace

PoseGraph parse_g2o(std::string_view text, const std::string& source) {
  text = checked_text(text, source);
  PoseGraph g;
  std::set<long long> vertex_ids;
  std::vector<std::pair<std::size_t, std::size_t>> edge_lines;  // edge index, line number
  std::size_t line_no = 0;
  detail::TextLines lines(text);
  std::string_view line;
  while (lines.next(line, line_no)) {
    // A line's leading byte-order marks are dropped as the file's are: a kept line can be the
    // first one written, and a line of marks alone is blank (found by the fuzz target).
    line = without_byte_order_marks(line);
    const auto t = detail::split_fields(line, detail::Separators::white_space);
    if (t.empty()) {
      continue;
    }
    // Comments and lines with other tags are kept verbatim (less trailing white space, so that a
    // rewrite reads back to the same text); only tags are reported as ignored.
    auto keep_line = [&] {
      std::string kept(line);
      while (!kept.empty() && (kept.back() == '\r' || kept.back() == ' ' || kept.back() == '\t')) {
        kept.pop_back();
      }
      g.order.emplace_back('o', g.other_lines.size());
      g.other_lines.push_back(std::move(kept));
    };
    if (t[0][0] == '#') {
      keep_line();
      continue;
    }
    const LineReader r{source, line_no};
    const std::string tag(t[0]);
    auto set_dimension = [&](int d) {
      if (g.dimension != 0 && g.dimension != d) {
        r.fail("expected only " + std::to_string(g.dimension) + "D elements, got " + tag);
      }
      g.dimension = d;
    };
    auto need = [&](std::size_t n) {
      if (t.size() != n) {
        r.fail("expected " + std::to_string(n - 1) + " values after " + tag + ", got " +
               std::to_string(t.size() - 1));
      }
    };
    if (tag == "VERTEX_SE3:QUAT" || tag == "VERTEX_SE2") {
      const bool three = tag == "VERTEX_SE3:QUAT";
      set_dimension(three ? 3 : 2);
      need(three ? 9 : 5);
      GraphVertex v{r.id(t[1]), r.numbers(t, 2)};
      if (three) {
        r.unit_quaternion(v.estimate, 3);
      }
      if (!vertex_ids.insert(v.id).second) {
        r.fail("expected each vertex id once, got " + std::to_string(v.id) + " again");
      }
      g.order.emplace_back('v', g.vertices.size());
      g.vertices.push_back(std::move(v));
    } else if (tag == "EDGE_SE3:QUAT" || tag == "EDGE_SE2") {
      const bool three = tag == "EDGE_SE3:QUAT";
      set_dimension(three ? 3 : 2);
      need(three ? 3 + 7 + 21 : 3 + 3 + 6);
      GraphEdge e;
      e.from = r.id(t[1]);
      e.to = r.id(t[2]);
      std::vector<double> all = r.numbers(t, 3);
      const std::size_t m = three ? 7 : 3;
      e.measurement.assign(all.begin(), all.begin() + static_cast<long>(m));
      e.information.assign(all.begin() + static_cast<long>(m), all.end());
      if (three) {
        r.unit_quaternion(e.measurement, 3);
      }
      edge_lines.emplace_back(g.edges.size(), line_no);
      g.order.emplace_back('e', g.edges.size());
      g.edges.push_back(std::move(e));
    } else if (tag == "FIX") {
      if (t.size() < 2) {
        r.fail("expected at least one vertex id after FIX");
      }
      for (std::size_t i = 1; i < t.size(); ++i) {
        g.order.emplace_back('f', g.fixed.size());
        g.fixed.push_back(r.id(t[i]));
      }
    } else {
      ++g.ignored_tags[tag];
      keep_line();
    }
  }
  if (g.vertices.empty() && g.edges.empty()) {
    throw InputError(source, "line 1", "expected g2o VERTEX or EDGE lines, got none");
  }
  // A graph that defines vertices must define every vertex its edges name.
  if (!g.vertices.empty()) {
    for (const auto& [index, line] : edge_lines) {
      const GraphEdge& e = g.edges[index];
      for (long long id : {e.from, e.to}) {
        if (!vertex_ids.count(id)) {
          throw InputError(
              source, "line " + std::to_string(line),
              "expected an edge between defined vertices, got vertex " + std::to_string(id));
        }
      }
    }
  }
  return g;
}

PoseGraph read_g2o_file(const std::string& path) {
  return parse_g2o(read_text_file(path), path);
}

std::string format_g2o(const PoseGraph& g) {
  std::string out;
  auto numbers = [&](const std::vector<double>& v) {
    for (double x : v) {
      out += ' ';
      out += format_number(x);  // appended, not concatenated (GCC 12 warns falsely on " " + s)
    }
  };
  for (const auto& [kind, i] : g.order) {
    switch (kind) {
      case 'v':
        out += g.dimension == 3 ? "VERTEX_SE3:QUAT " : "VERTEX_SE2 ";
        out += std::to_string(g.vertices[i].id);
        numbers(g.vertices[i].estimate);
        break;
      case 'e':
        out += g.dimension == 3 ? "EDGE_SE3:QUAT " : "EDGE_SE2 ";
        out += std::to_string(g.edges[i].from);
        out += ' ';
        out += std::to_string(g.edges[i].to);
        numbers(g.edges[i].measurement);
        numbers(g.edges[i].information);
        break;
      case 'f':
        out += "FIX ";
        out += std::to_string(g.fixed[i]);
        break;
      default:
        out += g.other_lines[i];
        break;
    }
    out += '\n';
  }
  return out;
}

bool looks_like_g2o(std::string_view text) {
  text = without_byte_order_marks(text);  // which the readers accept
  detail::TextLines lines(text);
  std::string_view line;
  std::size_t n = 0;
  while (lines.next(line, n)) {
    const auto f = detail::split_fields(line);
    if (f.empty() || f[0][0] == '#') {
      continue;
    }
    return f[0].rfind("VERTEX", 0) == 0 || f[0].rfind("EDGE", 0) == 0 || f[0] == "FIX";
  }
  return false;
}

}  // namespace gaittrust::io
