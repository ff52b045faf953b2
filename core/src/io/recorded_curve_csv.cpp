#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/io/recorded_curve_csv.hpp>
#include <gaittrust/text/number_format.hpp>
#include <gaittrust/text/text_file.hpp>
#include <numbers>

#include "text/key_value_line.hpp"
#include "text/text_lines.hpp"
#include "text/tokens.hpp"

namespace gaittrust::io {

namespace {

constexpr std::string_view kModelHeader = "phase,deviation_deg,angular_speed_deg_s";
constexpr std::string_view kRecordedHeader =
    "phase,deviation_deg,angular_speed_deg_s,deviation_min_deg,deviation_max_deg,cycles";

}  // namespace

std::string format_recorded_curve_csv(const RecordedCurve& curve, const std::string& sensor_axis,
                                      const std::string& reference) {
  std::string out = "# " + std::string(kCurveFormat);
  out += detail::key_value_item("source", "recording");
  out += detail::key_value_item("cycles_per_s", curve.cycles_per_s);
  out += detail::key_value_item("sensor_axis", sensor_axis);
  out += detail::key_value_item("reference", reference);
  out += detail::key_value_item("recorded_cycles", curve.cycles);
  out += detail::key_value_item("poses", curve.poses_used);
  out += "\n";
  out += kRecordedHeader;
  out += "\n";
  for (std::size_t i = 0; i < curve.bins.size(); ++i) {
    const RecordedBin& b = curve.bins[i];
    out += format_number(curve.phase(static_cast<int>(i)));
    out += ',';
    if (b.cycles > 0) {
      out += format_number(b.deviation_deg);
    }
    out += ',';
    // An empty bin (no recorded cycle) has no number but its phase and cycles, even when a
    // pose step crossed it (formats.md: `0.5,,,,,0`).
    if (b.cycles > 0 && b.speed_cycles > 0) {
      out += format_number(b.angular_speed_deg_s);
    }
    out += ',';
    if (b.cycles > 0) {
      out += format_number(b.deviation_min_deg) + "," + format_number(b.deviation_max_deg);
    } else {
      out += ',';
    }
    out += ',' + std::to_string(b.cycles) + '\n';
  }
  return out;
}

namespace {

// The recorded curve's comment line: the rate its speeds are at, and what it measured.
void read_curve_comment(const std::string& head, const std::string& source,
                        const std::string& where, CurveCsv& out) {
  for (auto& [key, value] :
       detail::parse_key_value_line(head, "# " + std::string(kCurveFormat), source, where)) {
    if (key == "window_begin_s" || key == "window_end_s") {
      // A joint log's steady window (curve --joint-log), in the log's time.
      if (!value.is_number() || !std::isfinite(value.get<double>())) {
        throw InputError(source, where + ", key " + key,
                         "expected a finite time in seconds, got " + value.dump());
      }
    } else if (key == "cycles_per_s" || key == "recorded_cycles" || key == "poses" ||
               key == "period_s") {
      if (!value.is_number() || !std::isfinite(value.get<double>()) || value.get<double>() < 0.0 ||
          ((key == "cycles_per_s" || key == "period_s") && value.get<double>() <= 0.0)) {
        throw InputError(source, where + ", key " + key,
                         std::string("expected a finite number ") +
                             (key == "cycles_per_s" || key == "period_s" ? "> 0" : ">= 0") +
                             ", got " + value.dump());
      }
      if (key == "cycles_per_s") {
        out.cycles_per_s = value.get<double>();
      }
      if (key == "poses" && value.get<double>() != std::floor(value.get<double>())) {
        throw InputError(source, where + ", key poses",
                         "expected a whole number of poses, got " + value.dump());
      }
    } else if (key == "source" || key == "sensor_axis" || key == "reference") {
      // Each says what `curve --recording` measured, in the words it writes.
      auto axis_text = [](std::string_view a) {
        return a.size() == 2 && std::string_view("+-").find(a[0]) != std::string_view::npos &&
               std::string_view("xyz").find(a[1]) != std::string_view::npos;
      };
      const std::string text = value.is_string() ? value.get<std::string>() : "";
      const bool is_axis = value.is_string() && axis_text(text);
      // frames:AXIS: the axis of --reference-frames' poses (conventions.md 15).
      const bool frames_axis = text.rfind("frames:", 0) == 0 && axis_text(text.substr(7));
      const bool ok = key == "source"        ? value == "recording"
                      : key == "sensor_axis" ? is_axis
                                             : is_axis || frames_axis || value == "travel";
      if (!ok) {
        throw InputError(source, where + ", key " + key,
                         std::string("expected ") +
                             (key == "source" ? "recording (a gait's curve has no comment line)"
                              : key == "sensor_axis"
                                  ? "an axis +x, -x, +y, -y, +z or -z"
                                  : "travel, an axis +x, -x, +y, -y, +z or -z, or frames:AXIS") +
                             ", got " + value.dump());
      }
    } else if (key.rfind("x-", 0) != 0) {
      throw InputError(source, where + ", key " + key,
                       "expected one of source, cycles_per_s, sensor_axis, reference, "
                       "recorded_cycles, poses, window_begin_s, window_end_s, period_s (or an x- "
                       "key)");
    }
  }
}

// One data row: its phase into phases, its values into out (speeds per cycle at `rate`).
void read_curve_row(std::string_view line, const std::string& source, const std::string& where,
                    double rate, std::vector<double>& phases, CurveCsv& out) {
  const std::size_t columns = out.recorded ? 6 : 3;
  std::vector<std::string_view> f;
  detail::split_cells(line, f);
  if (f.size() != columns) {
    throw InputError(source, where,
                     "expected " + std::to_string(columns) + " comma-separated values, got " +
                         std::to_string(f.size()));
  }
  double v[6] = {};
  for (std::size_t k = 0; k < columns; ++k) {
    if (f[k].empty()) {
      throw InputError(source, where,
                       "expected a number in every column, got an empty bin (no recorded cycle "
                       "reaches its phase, or its step to the next bin); record longer or use "
                       "fewer --bins");
    }
    if (!detail::parse_finite(f[k], v[k])) {
      throw InputError(source, where,
                       "expected a finite number in column " + std::to_string(k + 1) + ", got '" +
                           std::string(f[k]) + "'");
    }
  }
  if (!(v[1] >= 0.0 && v[1] <= 180.0)) {
    throw InputError(source, where,
                     "expected a deviation in [0, 180] deg, got " + format_number(v[1]));
  }
  if (v[2] < 0.0) {
    throw InputError(source, where, "expected an angular speed >= 0, got " + format_number(v[2]));
  }
  if (out.recorded) {
    long long n = 0;
    if (!(v[3] <= v[1] && v[1] <= v[4])) {
      throw InputError(source, where,
                       "expected deviation_min_deg <= deviation_deg <= deviation_max_deg");
    }
    if (!detail::parse_integer(f[5], n) || n < 1) {
      throw InputError(source, where,
                       "expected cycles a whole number >= 1, got '" + std::string(f[5]) + "'");
    }
    out.deviation_min_deg.push_back(v[3]);
    out.deviation_max_deg.push_back(v[4]);
    out.cycles.push_back(n);
  }
  phases.push_back(v[0]);
  out.curve.deviation_deg.push_back(v[1]);
  // Stored per cycle at the file's rate, so angular_speed_deg_s(i) gives the file's number.
  out.curve.angular_speed_rad_cycle.push_back(v[2] / rate * std::numbers::pi / 180.0);
}

// Enough rows, at the phases i / s of s evenly spaced samples.
void check_curve_phases(const std::vector<double>& phases, const std::vector<std::size_t>& row_line,
                        std::size_t last_line, const std::string& source) {
  const std::size_t s = phases.size();
  if (s < static_cast<std::size_t>(kMinSamples)) {
    throw InputError(
        source, "line " + std::to_string(last_line),
        "expected at least " + std::to_string(kMinSamples) + " rows, got " + std::to_string(s));
  }
  for (std::size_t i = 0; i < s; ++i) {
    const double expected = static_cast<double>(i) / static_cast<double>(s);
    if (!(std::fabs(phases[i] - expected) <= 1e-9)) {
      throw InputError(source, "line " + std::to_string(row_line[i]),
                       "expected phase " + format_number(expected) + " (row " + std::to_string(i) +
                           " of " + std::to_string(s) + " evenly spaced samples), got " +
                           format_number(phases[i]));
    }
  }
}

}  // namespace

CurveCsv parse_curve_csv(std::string_view text, const std::string& source) {
  detail::TextLines lines(text);
  std::string_view line;
  std::size_t line_no = 0;
  CurveCsv out;
  auto where = [&] { return "line " + std::to_string(line_no); };
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos || !lines.next(line, line_no)) {
    throw InputError(source, "line 1", "expected a curve CSV, got an empty file");
  }
  std::string head(detail::trim(line));
  if (!head.empty() && head[0] == '#') {
    read_curve_comment(head, source, where(), out);
    if (!lines.next(line, line_no)) {
      throw InputError(source, "line 2", "expected the header line after the comment line");
    }
    head = std::string(detail::trim(line));
  }
  if (head == kRecordedHeader) {
    out.recorded = true;
  } else if (head != kModelHeader) {
    throw InputError(source, where(),
                     "expected the header '" + std::string(kModelHeader) +
                         "' (gaittrust curve "
                         "--gait) or '" +
                         std::string(kRecordedHeader) + "' (gaittrust curve --recording)");
  }
  const double rate = out.cycles_per_s.value_or(1.0);
  out.curve.temporal_freq_rad_s = 2.0 * std::numbers::pi * rate;
  std::vector<double> phases;
  std::vector<std::size_t> row_line;
  while (lines.next(line, line_no)) {
    if (detail::trim(line).empty()) {
      continue;
    }
    if (phases.size() >= static_cast<std::size_t>(kMaxSamples)) {
      throw InputError(source, where(),
                       "expected at most " + std::to_string(kMaxSamples) + " rows");
    }
    read_curve_row(line, source, where(), rate, phases, out);
    row_line.push_back(line_no);
  }
  check_curve_phases(phases, row_line, line_no, source);
  out.curve.samples = static_cast<int>(phases.size());
  return out;
}

CurveCsv read_curve_csv(const std::string& path) {
  return parse_curve_csv(read_text_file(path, kTableMaxBytes), path);
}

}  // namespace gaittrust::io
