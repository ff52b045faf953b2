#include <algorithm>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <gaittrust/text/number_format.hpp>
#include <gaittrust/text/text_file.hpp>

#include "text/text_lines.hpp"
#include "text/tokens.hpp"

namespace gaittrust::io {

namespace {

// Splits a line into numbers; throws naming the line on anything that is not a finite number.
void numbers_of(std::string_view line, const std::string& source, std::size_t line_no,
                std::vector<std::string_view>& fields, std::vector<double>& out) {
  detail::split_fields(line, fields);
  out.clear();
  for (const auto f : fields) {
    double v = 0.0;
    if (!detail::parse_finite(f, v)) {
      throw InputError(source, "line " + std::to_string(line_no),
                       "expected a finite number, got '" + std::string(f) + "'");
    }
    out.push_back(v);
  }
}

}  // namespace

namespace {

// EuRoC MAV ground truth (state_groundtruth_estimate0/data.csv, or a leica0/vicon0 data.csv):
// "timestamp_ns, x, y, z, qw, qx, qy, qz[, 9 more]", told apart from TUM by its header comment
// (`#timestamp...p_RS_R_x...`) or, without one, by the 17 comma-separated values of a
// state_groundtruth_estimate0 row.
bool is_euroc_header(std::string_view comment) {
  return comment.rfind("#timestamp", 0) == 0 && comment.find("p_RS_R_x") != std::string_view::npos;
}

bool is_euroc_row(std::string_view line, const std::vector<std::string_view>& fields) {
  return fields.size() == 17 && line.find(',') != std::string_view::npos;
}

// The integer nanoseconds of a EuRoC time stamp as seconds, split so that no digit is lost to a
// double before the division (1403636579758555392 ns).
bool euroc_stamp_s(std::string_view token, double& out) {
  long long ns = 0;
  if (!detail::parse_integer(token, ns) || ns < 0) {
    return false;
  }
  out = static_cast<double>(ns / 1000000000) + static_cast<double>(ns % 1000000000) * 1e-9;
  return true;
}

// A EuRoC row's values, its stamp in seconds first; its width checked against the first row's
// (width 0: this is the first, and sets it). The stamp is an integer of nanoseconds: read apart
// (it is not a double's number).
void euroc_values(std::string_view line, const std::string& source, const std::string& where,
                  std::vector<std::string_view>& fields, std::vector<double>& v, int& width) {
  detail::split_fields(line, fields);
  if (fields.empty() || line.find(',') == std::string_view::npos) {
    throw InputError(source, where,
                     "expected comma-separated EuRoC values (timestamp [ns], p_RS_R_x [m], "
                     "..., q_RS_w, q_RS_x, q_RS_y, q_RS_z)");
  }
  double stamp = 0.0;
  if (!euroc_stamp_s(fields[0], stamp)) {
    throw InputError(
        source, where,
        "expected a EuRoC time stamp in integer nanoseconds, got '" + std::string(fields[0]) + "'");
  }
  v.clear();
  v.push_back(stamp);
  for (std::size_t i = 1; i < fields.size(); ++i) {
    double x = 0.0;
    if (!detail::parse_finite(fields[i], x)) {
      throw InputError(source, where,
                       "expected a finite number, got '" + std::string(fields[i]) + "'");
    }
    v.push_back(x);
  }
  if (width == 0) {
    if (v.size() != 8 && v.size() != 17) {
      throw InputError(source, where,
                       "expected 8 EuRoC values (timestamp [ns], p_RS_R_x, p_RS_R_y, "
                       "p_RS_R_z, q_RS_w, q_RS_x, q_RS_y, q_RS_z) or 17 (with velocity and "
                       "biases), got " +
                           std::to_string(v.size()));
    }
    width = static_cast<int>(v.size());
  } else if (static_cast<int>(v.size()) != width) {
    throw InputError(source, where,
                     "expected " + std::to_string(width) +
                         " values like the first EuRoC row, got " + std::to_string(v.size()));
  }
}

// A TUM or EuRoC row's pose (TUM: qx qy qz qw; EuRoC: qw qx qy qz).
StampedPose stamped_row_pose(const std::vector<double>& v, bool euroc, const std::string& source,
                             const std::string& where) {
  if (std::fabs(v[0]) > detail::kMaxAbsTimestamp_s) {
    throw InputError(source, where,
                     "expected a time stamp within -1e12 .. 1e12 s, got " + format_number(v[0]));
  }
  StampedPose p;
  p.timestamp_s = v[0];
  p.position = Eigen::Vector3d(v[1], v[2], v[3]);
  const Eigen::Quaterniond q = euroc ? Eigen::Quaterniond(v[4], v[5], v[6], v[7])
                                     : Eigen::Quaterniond(v[7], v[4], v[5], v[6]);
  // A norm that overflows would normalise to the zero quaternion.
  if (!(q.norm() >= 1e-12 && std::isfinite(q.norm()))) {
    throw InputError(source, where, "expected a non-zero quaternion of finite length");
  }
  p.orientation = q.normalized();
  return p;
}

// A KITTI row's pose (a 3x4 matrix), its time the row's index.
StampedPose kitti_row_pose(const std::vector<double>& v, std::size_t index,
                           const std::string& source, const std::string& where) {
  Eigen::Matrix3d r;
  r << v[0], v[1], v[2], v[4], v[5], v[6], v[8], v[9], v[10];
  // Re-orthonormalise (files carry 9 digits): the nearest rotation by SVD-free quaternion.
  const Eigen::Quaterniond q(r);
  // Negated so that a determinant that is not a number (inf - inf) is refused too.
  if (!(std::fabs(r.determinant() - 1.0) <= 1e-3)) {
    throw InputError(source, where, "expected a rotation matrix (determinant 1)");
  }
  StampedPose p;
  p.timestamp_s = static_cast<double>(index);
  p.position = Eigen::Vector3d(v[3], v[7], v[11]);
  p.orientation = q.normalized();
  return p;
}

}  // namespace

Trajectory parse_trajectory(std::string_view text, const std::string& source) {
  text = checked_text(text, source);
  Trajectory traj;
  std::size_t line_no = 0;
  int width = 0;  // 8: TUM, 12: KITTI, 8 or 17: EuRoC
  bool euroc = false;
  // A pose line has at least 8 one-digit numbers ("0 0 0 0 0 0 0 1\n"): reserving by that, not by
  // the line count, keeps a file of empty lines from reserving 64 bytes per byte.
  constexpr std::size_t kMinPoseLineBytes = 16;
  traj.poses.reserve(
      std::min(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1,
               text.size() / kMinPoseLineBytes + 1));
  detail::TextLines lines(text);
  std::string_view line;
  std::vector<std::string_view> fields;
  std::vector<double> v;
  while (lines.next(line, line_no)) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string_view::npos) {
      continue;
    }
    if (line[first] == '#') {
      if (width == 0 && is_euroc_header(line.substr(first))) {
        euroc = true;
      }
      continue;
    }
    const std::string where = "line " + std::to_string(line_no);
    if (width == 0 && !euroc) {
      detail::split_fields(line, fields);
      euroc = is_euroc_row(line, fields);
    }
    if (euroc) {
      euroc_values(line, source, where, fields, v, width);
    } else {
      numbers_of(line, source, line_no, fields, v);
    }
    if (width == 0) {
      if (v.size() != 8 && v.size() != 12) {
        throw InputError(source, where,
                         "expected 8 numbers (TUM: timestamp tx ty tz qx qy qz qw) or 12 (KITTI "
                         "3x4 pose), got " +
                             std::to_string(v.size()));
      }
      width = static_cast<int>(v.size());
      traj.stamped = width == 8;
    } else if (static_cast<int>(v.size()) != width) {
      throw InputError(source, where,
                       "expected " + std::to_string(width) +
                           " numbers like the first pose line, got " + std::to_string(v.size()));
    }
    if (!euroc && width != 8) {
      traj.poses.push_back(kitti_row_pose(v, traj.poses.size(), source, where));
      continue;
    }
    const StampedPose p = stamped_row_pose(v, euroc, source, where);
    if (!traj.poses.empty()) {
      const double last = traj.poses.back().timestamp_s;
      if (p.timestamp_s < last) {
        throw InputError(source, where,
                         "expected increasing time stamps, got " + format_number(p.timestamp_s) +
                             " after " + format_number(last));
      }
      if (p.timestamp_s == last) {
        traj.warnings.push_back(source + ": " + where + ": repeated time stamp " +
                                format_number(last) + ", keeping this row");
        traj.poses.back() = p;
        continue;
      }
    }
    traj.poses.push_back(p);
  }
  if (traj.poses.empty()) {
    throw InputError(source, "line 1", "expected at least one pose, got none");
  }
  return traj;
}

Trajectory read_trajectory_file(const std::string& path) {
  return parse_trajectory(read_text_file(path), path);
}

std::string format_tum(const Trajectory& t) {
  std::string out = "# timestamp tx ty tz qx qy qz qw\n";
  for (const auto& p : t.poses) {
    const auto& q = p.orientation;
    for (double v : {p.timestamp_s, p.position.x(), p.position.y(), p.position.z(), q.x(), q.y(),
                     q.z(), q.w()}) {
      out += format_number(v);
      out += ' ';
    }
    out.back() = '\n';
  }
  return out;
}

}  // namespace gaittrust::io
