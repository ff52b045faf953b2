#include <algorithm>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/io/atomic_file.hpp>
#include <gaittrust/io/number_format.hpp>
#include <gaittrust/io/text_file.hpp>
#include <gaittrust/io/trajectory_file.hpp>

#include "io/text_lines.hpp"
#include "io/tokens.hpp"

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

Trajectory parse_trajectory(std::string_view text, const std::string& source) {
  text = checked_text(text, source);
  Trajectory traj;
  std::size_t line_no = 0;
  int width = 0;  // 8: TUM, 12: KITTI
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
    if (first == std::string_view::npos || line[first] == '#') {
      continue;
    }
    numbers_of(line, source, line_no, fields, v);
    if (width == 0) {
      if (v.size() != 8 && v.size() != 12) {
        throw InputError(source, "line " + std::to_string(line_no),
                         "expected 8 numbers (TUM: timestamp tx ty tz qx qy qz qw) or 12 (KITTI "
                         "3x4 pose), got " +
                             std::to_string(v.size()));
      }
      width = static_cast<int>(v.size());
      traj.stamped = width == 8;
    } else if (static_cast<int>(v.size()) != width) {
      throw InputError(source, "line " + std::to_string(line_no),
                       "expected " + std::to_string(width) +
                           " numbers like the first pose line, got " + std::to_string(v.size()));
    }
    StampedPose p;
    if (width == 8) {
      if (std::fabs(v[0]) > detail::kMaxAbsTimestamp_s) {
        throw InputError(
            source, "line " + std::to_string(line_no),
            "expected a time stamp within -1e12 .. 1e12 s, got " + format_number(v[0]));
      }
      p.timestamp_s = v[0];
      p.position = Eigen::Vector3d(v[1], v[2], v[3]);
      const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
      // A norm that overflows would normalise to the zero quaternion.
      if (!(q.norm() >= 1e-12 && std::isfinite(q.norm()))) {
        throw InputError(source, "line " + std::to_string(line_no),
                         "expected a non-zero quaternion of finite length");
      }
      p.orientation = q.normalized();
      if (!traj.poses.empty()) {
        const double last = traj.poses.back().timestamp_s;
        if (p.timestamp_s < last) {
          throw InputError(source, "line " + std::to_string(line_no),
                           "expected increasing time stamps, got " + format_number(p.timestamp_s) +
                               " after " + format_number(last));
        }
        if (p.timestamp_s == last) {
          traj.warnings.push_back(source + ": line " + std::to_string(line_no) +
                                  ": repeated time stamp " + format_number(last) +
                                  ", keeping this row");
          traj.poses.back() = p;
          continue;
        }
      }
    } else {
      Eigen::Matrix3d r;
      r << v[0], v[1], v[2], v[4], v[5], v[6], v[8], v[9], v[10];
      // Re-orthonormalise (files carry 9 digits): the nearest rotation by SVD-free quaternion.
      const Eigen::Quaterniond q(r);
      // Negated so that a determinant that is not a number (inf - inf) is refused too.
      if (!(std::fabs(r.determinant() - 1.0) <= 1e-3)) {
        throw InputError(source, "line " + std::to_string(line_no),
                         "expected a rotation matrix (determinant 1)");
      }
      p.timestamp_s = static_cast<double>(traj.poses.size());
      p.position = Eigen::Vector3d(v[3], v[7], v[11]);
      p.orientation = q.normalized();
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
