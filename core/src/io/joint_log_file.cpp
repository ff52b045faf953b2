#include <algorithm>
#include <cctype>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/io/joint_log_file.hpp>
#include <gaittrust/text/number_format.hpp>
#include <gaittrust/text/text_file.hpp>
#include <numbers>
#include <optional>

#include "text/text_lines.hpp"
#include "text/tokens.hpp"

namespace gaittrust::io {

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

bool is_time_name(std::string_view name) {
  const std::string n = lower(name);
  return n == "time" || n == "t" || n == "stamp" || n == "timestamp" || n == "time_s";
}

// The file's cells as numbers, row-major, with the header (if the first line is not all numbers).
struct Table {
  std::vector<std::string> header;
  std::vector<double> cells;
  std::vector<std::size_t> line_of_row;
  std::size_t columns = 0;
  std::size_t rows() const { return line_of_row.size(); }
  double at(std::size_t r, std::size_t c) const { return cells[r * columns + c]; }
};

std::string column_name(const Table& t, std::size_t c) {
  return "column " + std::to_string(c + 1) +
         (t.header.empty() ? std::string() : " (" + t.header[c] + ")");
}

Table read_table(std::string_view text, const std::string& source) {
  Table t;
  detail::TextLines lines(text);
  std::string_view line;
  std::size_t line_no = 0;
  std::vector<std::string_view> cells;
  while (lines.next(line, line_no)) {
    line = detail::trim(line);
    if (line.empty() || line[0] == '#') {
      continue;
    }
    detail::split_cells(line, cells);
    const std::string where = "line " + std::to_string(line_no);
    if (t.columns == 0) {
      t.columns = cells.size();
      double v = 0.0;
      const bool numbers = std::all_of(cells.begin(), cells.end(), [&](std::string_view c) {
        return detail::parse_number(c, v);
      });
      const bool names = std::none_of(cells.begin(), cells.end(), [&](std::string_view c) {
        return detail::parse_number(c, v);
      });
      if (!numbers && !names) {  // one bad cell in the first row is not a header
        for (std::size_t c = 0; c < cells.size(); ++c) {
          if (!detail::parse_finite(cells[c], v)) {
            throw InputError(source, where + ", column " + std::to_string(c + 1),
                             "expected a finite number (or a header line of names only), got '" +
                                 std::string(cells[c]) + "'");
          }
        }
      }
      if (!numbers) {  // a header: names, each non-empty
        for (const auto& c : cells) {
          if (c.empty()) {
            throw InputError(source, where,
                             "expected a name in every header cell, got an empty one");
          }
          t.header.emplace_back(c);
        }
        continue;
      }
    }
    if (cells.size() != t.columns) {
      throw InputError(source, where,
                       "expected " + std::to_string(t.columns) + " comma-separated values (as " +
                           (t.header.empty() ? "the first row" : "the header") + "), got " +
                           std::to_string(cells.size()));
    }
    for (std::size_t c = 0; c < cells.size(); ++c) {
      double v = 0.0;
      if (!detail::parse_finite(cells[c], v)) {
        throw InputError(source, where + ", " + column_name(t, c),
                         "expected a finite number, got '" + std::string(cells[c]) + "'");
      }
      t.cells.push_back(v);
    }
    t.line_of_row.push_back(line_no);
  }
  if (t.rows() < 2) {
    throw InputError(source, "",
                     "expected at least two rows of joint angles, got " + std::to_string(t.rows()));
  }
  return t;
}

std::optional<std::size_t> header_column(const Table& t, const std::string& name) {
  for (std::size_t c = 0; c < t.header.size(); ++c) {
    if (t.header[c] == name) {
      return c;
    }
  }
  return std::nullopt;
}

bool strictly_increasing(const Table& t, std::size_t c) {
  for (std::size_t r = 1; r < t.rows(); ++r) {
    if (!(t.at(r, c) > t.at(r - 1, c))) {
      return false;
    }
  }
  return true;
}

// No joint turns beyond two full turns either way; a column that does cannot be an angle.
bool can_be_angle(const Table& t, std::size_t c) {
  for (std::size_t r = 0; r < t.rows(); ++r) {
    if (std::fabs(t.at(r, c)) > 4.0 * std::numbers::pi) {
      return false;
    }
  }
  return true;
}

std::size_t auto_time_column(const Table& t, const std::string& source) {
  std::vector<std::size_t> named;
  for (std::size_t c = 0; c < t.header.size(); ++c) {
    if (is_time_name(t.header[c])) {
      named.push_back(c);
    }
  }
  if (named.size() == 1) {
    return named[0];
  }
  if (named.size() > 1) {
    throw InputError(source, "header",
                     "expected one time column, got " + column_name(t, named[0]) + " and " +
                         column_name(t, named[1]) + ": --time-column N or NAME decides");
  }
  std::vector<std::size_t> rising, not_angles;
  for (std::size_t c = 0; c < t.columns; ++c) {
    if (strictly_increasing(t, c)) {
      rising.push_back(c);
      if (!can_be_angle(t, c)) {
        not_angles.push_back(c);
      }
    }
  }
  if (rising.size() == 1) {
    return rising[0];
  }
  if (not_angles.size() == 1) {
    return not_angles[0];
  }
  std::vector<std::size_t> beyond_angles;
  for (std::size_t c = 0; c < t.columns; ++c) {
    if (!can_be_angle(t, c)) {
      beyond_angles.push_back(c);
    }
  }
  if (rising.empty() && beyond_angles.size() == 1) {
    return beyond_angles[0];  // the time, though it does not increase: check_times names the line
  }
  if (rising.empty()) {
    throw InputError(source, "",
                     "expected a time column (strictly increasing seconds, or a header naming "
                     "time, t, stamp, timestamp or time_s), found none: --time-column N or NAME "
                     "names it (its rows are then checked one by one)");
  }
  throw InputError(source, "",
                   "expected one time column, got " + std::to_string(rising.size()) +
                       " strictly increasing columns (" + column_name(t, rising[0]) + ", " +
                       column_name(t, rising[1]) + (rising.size() > 2 ? ", ..." : "") +
                       "): --time-column N or NAME decides");
}

std::size_t chosen_time_column(const Table& t, const std::string& choice,
                               const std::string& source) {
  if (choice.empty() || choice == "auto") {
    return auto_time_column(t, source);
  }
  long long n = 0;
  if (detail::parse_integer(choice, n)) {
    if (n < 1 || static_cast<std::size_t>(n) > t.columns) {
      throw InputError("--time-column", "",
                       "expected a column 1 .. " + std::to_string(t.columns) + " of " + source +
                           ", got " + choice);
    }
    return static_cast<std::size_t>(n - 1);
  }
  if (const auto c = header_column(t, choice)) {
    return *c;
  }
  throw InputError("--time-column", "",
                   "expected auto, a column number or a header name of " + source + ", got '" +
                       choice + "'" + (t.header.empty() ? " (the file has no header)" : ""));
}

std::vector<std::size_t> chosen_joint_columns(const Table& t, std::size_t time_column,
                                              const JointLogColumns& choice,
                                              const std::string& source) {
  std::vector<std::size_t> out;
  if (!choice.joint_names.empty()) {
    if (t.header.empty()) {
      throw InputError("--joints", "",
                       "expected a header line in " + source + " to find joints by name");
    }
    for (const auto& name : choice.joint_names) {
      if (std::count(choice.joint_names.begin(), choice.joint_names.end(), name) > 1) {
        throw InputError("--joints", "", "expected each joint once, got '" + name + "' twice");
      }
      if (std::count(t.header.begin(), t.header.end(), name) > 1) {
        throw InputError(source, "header",
                         "expected one column named '" + name + "' (--joints), got several");
      }
      const auto c = header_column(t, name);
      if (!c) {
        throw InputError(source, "header", "expected a column named '" + name + "' (--joints)");
      }
      out.push_back(*c);
    }
  } else if (!choice.joint_columns.empty()) {
    const auto colon = choice.joint_columns.find(':');
    long long a = 0, b = 0;
    if (colon == std::string::npos ||
        !detail::parse_integer(std::string_view(choice.joint_columns).substr(0, colon), a) ||
        !detail::parse_integer(std::string_view(choice.joint_columns).substr(colon + 1), b) ||
        a < 1 || b < a || static_cast<std::size_t>(b) > t.columns) {
      throw InputError("--joint-columns", "",
                       "expected A:B with 1 <= A <= B <= " + std::to_string(t.columns) +
                           " (the columns of " + source + "), got '" + choice.joint_columns + "'");
    }
    for (long long c = a; c <= b; ++c) {
      out.push_back(static_cast<std::size_t>(c - 1));
    }
  } else {
    for (std::size_t c = 0; c < t.columns; ++c) {
      if (c != time_column) {
        out.push_back(c);
      }
    }
  }
  if (std::find(out.begin(), out.end(), time_column) != out.end()) {
    throw InputError(
        source, "",
        column_name(t, time_column) + " is the time column: expected joint columns without it");
  }
  if (out.empty()) {
    throw InputError(source, "", "expected at least one joint column beside the time column");
  }
  return out;
}

}  // namespace

JointLog parse_joint_log(std::string_view text, const std::string& source,
                         const JointLogColumns& columns) {
  text = checked_text(text, source);
  const Table t = read_table(text, source);
  const std::size_t time_column = chosen_time_column(t, columns.time_column, source);
  const std::vector<std::size_t> joint_columns =
      chosen_joint_columns(t, time_column, columns, source);
  JointLog log;
  log.source = source;
  log.joints = static_cast<int>(joint_columns.size());
  log.line_of_row = t.line_of_row;
  for (const std::size_t c : joint_columns) {
    if (!t.header.empty()) {
      log.joint_names.push_back(t.header[c]);
    }
  }
  log.time_s.reserve(t.rows());
  log.angles_rad.reserve(t.rows() * joint_columns.size());
  for (std::size_t r = 0; r < t.rows(); ++r) {
    log.time_s.push_back(t.at(r, time_column));  // checked with the times' order below
    for (const std::size_t c : joint_columns) {
      const double a = t.at(r, c);
      if (std::fabs(a) > 4.0 * std::numbers::pi) {
        throw InputError(source,
                         "line " + std::to_string(t.line_of_row[r]) + ", " + column_name(t, c),
                         "expected a joint angle in radians within +-4 pi, got " +
                             format_number(a) + " (is this column the time, or degrees?)");
      }
      log.angles_rad.push_back(a);
    }
  }
  check_joint_log(log, "line");
  return log;
}

void check_joint_log(const JointLog& log, const std::string& row_word) {
  auto where = [&](std::size_t r) { return row_word + " " + std::to_string(log.line_of_row[r]); };
  if (log.rows() < 2) {
    throw InputError(
        log.source, "",
        "expected at least two rows of joint angles, got " + std::to_string(log.rows()));
  }
  for (std::size_t r = 0; r < log.rows(); ++r) {
    if (!(std::fabs(log.time_s[r]) <= detail::kMaxAbsTimestamp_s)) {
      throw InputError(log.source, where(r),
                       "expected a time within +-1e12 s, got " + format_number(log.time_s[r]));
    }
    for (int j = 0; j < log.joints; ++j) {
      const double a = log.row(r)[static_cast<std::size_t>(j)];
      if (!(std::fabs(a) <= 4.0 * std::numbers::pi)) {
        const std::string joint = static_cast<std::size_t>(j) < log.joint_names.size()
                                      ? log.joint_names[static_cast<std::size_t>(j)]
                                      : std::to_string(j + 1);
        throw InputError(
            log.source, where(r) + ", joint " + joint,
            "expected a joint angle in radians within +-4 pi, got " + format_number(a));
      }
    }
    if (r == 0) {
      continue;
    }
    const double dt = log.time_s[r] - log.time_s[r - 1];
    if (!(dt > 0.0)) {
      throw InputError(log.source, where(r),
                       "expected time to increase, got " + format_number(log.time_s[r]) +
                           " s after " + format_number(log.time_s[r - 1]) + " s on " +
                           where(r - 1));
    }
    if (dt > kMaxJointLogGap_s) {
      throw InputError(log.source, where(r),
                       "expected samples at most " + format_number(kMaxJointLogGap_s) +
                           " s apart, got a gap of " + format_number(dt) + " s after " +
                           where(r - 1) + " (split the log where the recording stopped)");
    }
  }
}

JointLog select_joints_by_name(const JointLog& log, const std::vector<std::string>& names,
                               const std::string& what) {
  std::vector<std::size_t> from;
  for (const auto& name : names) {
    if (std::count(names.begin(), names.end(), name) > 1) {
      throw InputError(what, "", "expected each joint once, got '" + name + "' twice");
    }
    const auto it = std::find(log.joint_names.begin(), log.joint_names.end(), name);
    if (it == log.joint_names.end()) {
      std::string have;
      for (const auto& n : log.joint_names) {
        have += (have.empty() ? "" : ", ") + n;
      }
      throw InputError(log.source, "joint " + name,
                       "expected a joint named '" + name + "' (" + what + "), the log has " +
                           (have.empty() ? std::string("no joint names") : have));
    }
    from.push_back(static_cast<std::size_t>(it - log.joint_names.begin()));
  }
  JointLog out = log;
  out.joint_names = names;
  out.joints = static_cast<int>(names.size());
  out.angles_rad.clear();
  out.angles_rad.reserve(log.rows() * names.size());
  for (std::size_t r = 0; r < log.rows(); ++r) {
    for (const std::size_t j : from) {
      out.angles_rad.push_back(log.row(r)[j]);
    }
  }
  return out;
}

JointLog read_joint_log(const std::string& path, const JointLogColumns& columns) {
  return parse_joint_log(read_text_file(path), path, columns);
}

}  // namespace gaittrust::io
