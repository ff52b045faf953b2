#include <gaittrust/error.hpp>
#include <gaittrust/io/phase_log_file.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <gaittrust/text/text_file.hpp>
#include <gaittrust/trust/trust.hpp>

#include "text/text_lines.hpp"
#include "text/tokens.hpp"

namespace gaittrust::io {

PhaseLog parse_phase_log(std::string_view text, const std::string& source) {
  text = checked_text(text, source);
  PhaseLog log;
  std::size_t line_no = 0, last_line = 1;
  bool header = false;
  detail::TextLines lines(text);
  std::string_view line;
  while (lines.next(line, line_no)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) {
      line.remove_suffix(1);
    }
    if (line.empty() || line[0] == '#') {
      continue;
    }
    last_line = line_no;
    const std::string where = "line " + std::to_string(line_no);
    if (!header) {
      if (line != "timestamp_s,phase") {
        throw InputError(source, where, "expected the header 'timestamp_s,phase'");
      }
      header = true;
      continue;
    }
    const auto comma = line.find(',');
    double t = 0, p = 0;
    if (comma == std::string_view::npos || !detail::parse_finite(line.substr(0, comma), t) ||
        !detail::parse_finite(line.substr(comma + 1), p)) {
      throw InputError(source, where, "expected 'timestamp_s,phase' with two finite numbers");
    }
    if (!detail::parse_timestamp_s(line.substr(0, comma), t)) {
      throw InputError(source, where,
                       "expected a time stamp within -1e12 .. 1e12 s, got '" +
                           std::string(line.substr(0, comma)) + "'");
    }
    if (p < 0.0 || p >= 1.0) {
      throw InputError(source, where, "expected a phase in [0, 1)");
    }
    if (!log.timestamp_s.empty() && t <= log.timestamp_s.back()) {
      throw InputError(source, where, "expected strictly increasing time stamps");
    }
    log.append(t, p);
  }
  if (!header) {
    throw InputError(source, "line 1", "expected the header 'timestamp_s,phase'");
  }
  if (log.timestamp_s.size() < 2) {
    throw InputError(source, "line " + std::to_string(last_line), "expected at least two rows");
  }
  return log;
}

PhaseLog read_phase_log(const std::string& path) {
  return parse_phase_log(read_text_file(path), path);
}

}  // namespace gaittrust::io
